#pragma once
#include <fstream>
#include <sstream>
#include <string>

namespace demir::test {

inline std::string data_path(const std::string& name) { return std::string(DEMIR_PSPLIB_DATA) + "/" + name; }

inline std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace demir::test
