#pragma once
// The join's challenge–response (docs/distributed.md, "Joining"): the world answers a Hello
// with a fresh random nonce; the agent proves it holds the same config digest by returning
//   BLAKE2b-256 keyed by the digest, of  "demir-join-v2" 0x00 nonce robot
// The digest never crosses the wire, and a proof answers one nonce for one robot only, so a
// recorded join is worth nothing on another connection or to another world.
#include <string>
#include <string_view>

namespace demir::distributed {

inline constexpr std::size_t kNonceBytes = 32;
inline constexpr std::size_t kProofBytes = 32;

// kNonceBytes from libsodium's CSPRNG.
[[nodiscard]] std::string make_nonce();

// The proof for `nonce` and `robot` under `key` (config_digest(), 32 bytes).
[[nodiscard]] std::string hello_proof(std::string_view key, std::string_view nonce, std::string_view robot);

// Whether `mac` is that proof; compared in constant time, any length accepted.
[[nodiscard]] bool proof_matches(std::string_view mac, std::string_view key, std::string_view nonce, std::string_view robot);

}  // namespace demir::distributed
