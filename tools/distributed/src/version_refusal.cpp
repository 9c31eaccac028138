#include "version_refusal.hpp"

#include <demir/distributed/control_codec.hpp>

namespace demir::distributed {

std::optional<std::uint32_t> foreign_hello_version(std::string_view bytes, std::size_t max_bytes) {
  if (bytes.size() > max_bytes) return std::nullopt;
  control::Frame f;
  if (!f.ParseFromArray(bytes.data(), static_cast<int>(bytes.size()))) return std::nullopt;
  if (f.version() == kControlVersion || !f.has_hello()) return std::nullopt;
  return f.version();
}

std::string version_mismatch(std::uint32_t theirs) {
  return "this world speaks control protocol version " + std::to_string(kControlVersion) + ", the agent version " +
         std::to_string(theirs) + " (run the same demir release for the world and its agents)";
}

std::string encode_version_refusal(std::uint32_t theirs) {
  control::Frame f;
  f.set_version(theirs);  // not encode(): that stamps this build's version, which the peer refuses
  f.mutable_welcome()->set_accepted(false);
  f.mutable_welcome()->set_error(version_mismatch(theirs));
  return f.SerializeAsString();
}

}  // namespace demir::distributed
