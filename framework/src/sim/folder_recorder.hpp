#pragma once
// The output folder's recorder: events.jsonl, trajectories.csv and summary.json (docs/events.md),
// in a folder claimed as demir's (output_folder.hpp).
#include <demir/sim/recorder.hpp>

#include <filesystem>
#include <fstream>

namespace demir::sim {

class FolderRecorder final : public Recorder {
 public:
  // Throws InputError when the folder cannot be claimed or written.
  FolderRecorder(const std::filesystem::path& dir, bool overwrite);
  void event(const agent::Event& e, std::string_view line) override;
  void pose(double t, const std::string& robot, const Pose2& pose) override;
  void finish(const std::string& summary) override;

 private:
  std::filesystem::path dir_;
  std::ofstream events_, trajectories_;
};

}  // namespace demir::sim
