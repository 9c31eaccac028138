#pragma once
// WorldFeatures: what a world model provides (WorldModel::features()) and what a task type needs
// of the world its tasks run in (TaskType::world_needs()). Validation refuses a task whose type
// needs something the run's world lacks, at the task (docs/config.md, "Validation"): a deliver
// task in a world without a gripper could only be "achieved" falsely.
#include <demir/core/export.hpp>

#include <string>
#include <vector>

namespace demir {

struct WorldFeatures {
  bool spatial{false};     // space: robots have positions and travel takes time
  bool collisions{false};  // bodies and walls do not pass through each other
  bool proximity{false};   // IR proximity sensors (RobotState::proximity)
  bool gripper{false};     // a robot can hold an item and carry it (RobotState::held)
  bool camera{false};      // robots see objects (RobotState::seen)
  bool pushing{false};     // movable objects: a box moves when pushed, against its friction
};

// What `needed` has and `provided` lacks, named for messages ("space", "a gripper", ...), in the
// order of the fields.
DEMIR_API std::vector<std::string> missing_features(const WorldFeatures& needed, const WorldFeatures& provided);
// Every feature `f` has, named the same way.
DEMIR_API std::vector<std::string> feature_names(const WorldFeatures& f);

}  // namespace demir
