#pragma once
// read_input_file: how demir reads every input file (configs, missions, PSPLIB instances).
#include <demir/core/export.hpp>

#include <cstdint>
#include <string>

namespace demir {

// The whole content of the regular file at `path` (symlinks followed). Throws InputError at
// `path` for a missing file, a directory, anything else that is not a regular file (a FIFO, a
// device, a socket: these are never opened for reading, so a FIFO cannot block the caller), an
// unreadable file, or one larger than `max_bytes`.
DEMIR_API std::string read_input_file(const std::string& path, std::uintmax_t max_bytes);

}  // namespace demir
