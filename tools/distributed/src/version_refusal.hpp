#pragma once
// The world's answer to a Hello of another control protocol version (docs/distributed.md,
// "Versions"). Every version keeps Frame.version, Frame.hello, Frame.welcome and Welcome's
// accepted and error as control.proto numbers them, so a refusal stamped with the peer's own
// version passes the peer's decoder: an agent of any version prints why and exits instead of
// waiting out its timeout or reading "config mismatch". The refusal names the two versions and
// nothing else, whatever robot the Hello names: a peer that has proved nothing learns nothing
// about the config, the team or the run.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace demir::distributed {

// The version of `bytes` when they are one control frame holding a Hello, of a version other
// than this build's; nullopt for anything else (which decode() then refuses as usual).
[[nodiscard]] std::optional<std::uint32_t> foreign_hello_version(std::string_view bytes, std::size_t max_bytes);

// Why a Hello of version `theirs` is refused: both versions, and what to do about it.
[[nodiscard]] std::string version_mismatch(std::uint32_t theirs);

// Welcome{accepted: false, error: version_mismatch(theirs)} in a Frame of version `theirs`.
[[nodiscard]] std::string encode_version_refusal(std::uint32_t theirs);

}  // namespace demir::distributed
