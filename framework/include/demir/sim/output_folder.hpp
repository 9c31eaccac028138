#pragma once
// The folder a run writes into (--out). demir writes only its own files there and replaces them
// only where that is safe: in a folder it marked as its own (the marker file below, written on
// first use), a file that starts as demir's outputs do (a folder from before the marker), or
// when the user asked (--overwrite). A file demir did not write is never replaced or removed,
// and a link among its file names is refused: writing through it would change a file outside
// the folder.
#include <demir/core/export.hpp>

#include <filesystem>
#include <string>
#include <vector>

namespace demir::sim {

// The names demir writes in an output folder (files, and `agents/` for demir launch's logs).
DEMIR_API const std::vector<std::string>& output_names();
inline constexpr const char* kOutputMarker = ".demir-output";

// Creates `dir` if needed and marks it as demir's. Throws InputError, leaving everything as it
// was, when `dir` is not a folder, when one of output_names() there is a link or of the wrong
// type, or when one that is not demir's exists in a folder without the marker and `overwrite`
// is false.
DEMIR_API void claim_output_folder(const std::filesystem::path& dir, bool overwrite);

}  // namespace demir::sim
