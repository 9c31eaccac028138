#include <demir/distributed/config_hash.hpp>

#include <sodium.h>

#include <filesystem>
#include <stdexcept>

namespace demir::distributed {

namespace {

void update(crypto_generichash_state& st, const std::string& s) {
  crypto_generichash_update(&st, reinterpret_cast<const unsigned char*>(s.data()), s.size());
}

}  // namespace

std::string config_digest(const RunConfig& config) {
  if (sodium_init() < 0) throw std::runtime_error("libsodium failed to initialise");
  const YAML::Node root = load_yaml_file(config.source_file);
  YAML::Node copy = YAML::Clone(root);
  if (copy.IsMap()) copy.remove("distributed");
  crypto_generichash_state st;
  crypto_generichash_init(&st, nullptr, 0, crypto_generichash_BYTES);
  update(st, YAML::Dump(copy));
  if (copy.IsMap() && copy["mission"] && copy["mission"].IsScalar()) {
    std::filesystem::path m = copy["mission"].as<std::string>();
    if (m.is_relative()) m = std::filesystem::path(config.source_file).parent_path() / m;
    update(st, "\n--- mission\n");
    update(st, YAML::Dump(load_yaml_file(m.string())));
  }
  std::string digest(crypto_generichash_BYTES, '\0');
  crypto_generichash_final(&st, reinterpret_cast<unsigned char*>(digest.data()), digest.size());
  return digest;
}

std::string config_hash(const RunConfig& config) {
  const std::string d = config_digest(config);
  std::string hex(d.size() * 2 + 1, '\0');
  sodium_bin2hex(hex.data(), hex.size(), reinterpret_cast<const unsigned char*>(d.data()), d.size());
  hex.pop_back();
  return hex;
}

}  // namespace demir::distributed
