#pragma once
// `--seed N` of run, world and launch: read as the config's `seed:` is, an integer from 0 to
// 2^64 - 1, refused otherwise (never wrapped, saturated or ignored).
#include <demir/core/error.hpp>

#include <charconv>
#include <cstdint>
#include <optional>
#include <string>

namespace demir::cli {

// nullopt when the flag was not given (empty text).
inline std::optional<std::uint64_t> seed_flag(const std::string& text) {
  if (text.empty()) return std::nullopt;
  std::uint64_t seed = 0;
  const char* end = text.data() + text.size();
  // Digits only (no sign, space or exponent); from_chars then refuses what 64 bits cannot hold.
  const bool digits = text.find_first_not_of("0123456789") == std::string::npos;
  const auto [ptr, ec] = std::from_chars(text.data(), end, seed);
  if (!digits || ec != std::errc() || ptr != end)
    throw InputError("--seed '" + text + "': expected an integer from 0 to 18446744073709551615");
  return seed;
}

}  // namespace demir::cli
