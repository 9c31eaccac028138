#include <demir/interfaces/world_features.hpp>

#include <utility>

namespace demir {

namespace {

// Each feature with its name, in the order of the fields.
std::vector<std::pair<bool, const char*>> listed(const WorldFeatures& f) {
  return {{f.spatial, "space"},           {f.collisions, "collisions"}, {f.proximity, "proximity sensors"},
          {f.gripper, "a gripper"},       {f.camera, "a camera"},       {f.pushing, "movable objects (pushing)"}};
}

}  // namespace

std::vector<std::string> missing_features(const WorldFeatures& needed, const WorldFeatures& provided) {
  const auto want = listed(needed), have = listed(provided);
  std::vector<std::string> out;
  for (std::size_t i = 0; i < want.size(); ++i)
    if (want[i].first && !have[i].first) out.emplace_back(want[i].second);
  return out;
}

std::vector<std::string> feature_names(const WorldFeatures& f) {
  std::vector<std::string> out;
  for (const auto& [on, name] : listed(f))
    if (on) out.emplace_back(name);
  return out;
}

}  // namespace demir
