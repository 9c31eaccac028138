#include <demir/distributed/config_hash.hpp>

#include <cstdint>
#include <cstdio>
#include <filesystem>

namespace demir::distributed {

namespace {

std::uint64_t fnv1a(std::uint64_t h, const std::string& s) {
  for (unsigned char c : s) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

}  // namespace

std::string config_hash(const RunConfig& config) {
  const YAML::Node root = load_yaml_file(config.source_file);
  YAML::Node copy = YAML::Clone(root);
  if (copy.IsMap()) copy.remove("distributed");
  std::uint64_t h = fnv1a(14695981039346656037ull, YAML::Dump(copy));
  if (copy.IsMap() && copy["mission"] && copy["mission"].IsScalar()) {
    std::filesystem::path m = copy["mission"].as<std::string>();
    if (m.is_relative()) m = std::filesystem::path(config.source_file).parent_path() / m;
    h = fnv1a(h, "\n--- mission\n");
    h = fnv1a(h, YAML::Dump(load_yaml_file(m.string())));
  }
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
  return hex;
}

}  // namespace demir::distributed
