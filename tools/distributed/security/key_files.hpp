#pragma once
// What `demir keys generate` does: a fresh CURVE pair per principal (the world, each robot),
// written as DIR/<id>.key (0600) and DIR/<id>.pub.
#include <filesystem>
#include <string>
#include <vector>

namespace demir::distributed {

// The world's principal id: its files are world.key and world.pub.
inline constexpr const char* kWorldPrincipal = "world";

// Creates `dir` (mode 0700) when missing and writes a pair for each id, in order. Checks
// everything before writing anything: ids that cannot be file names (empty, '/', "." or "..",
// whitespace or control characters), duplicates, and, unless `force`, every file that already
// exists — all reported together as InputErrors, so nothing is half done. Returns the files written.
std::vector<std::filesystem::path> generate_key_files(const std::filesystem::path& dir,
                                                      const std::vector<std::string>& ids, bool force);

}  // namespace demir::distributed
