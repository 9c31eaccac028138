#pragma once
// A printable form of a routing identity or robot id from a peer, which may be binary.
#include <string>
#include <string_view>

namespace demir::distributed {

inline std::string printable(std::string_view id) {
  std::string out;
  for (unsigned char c : id.substr(0, 64)) {
    if (c >= 0x20 && c < 0x7f) {
      out += static_cast<char>(c);
    } else {
      static const char* hex = "0123456789abcdef";
      out += "\\x";
      out += hex[c >> 4];
      out += hex[c & 15];
    }
  }
  if (id.size() > 64) out += "...";
  return out;
}

}  // namespace demir::distributed
