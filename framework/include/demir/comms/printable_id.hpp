#pragma once
// A printable form of a routing identity or robot id from a peer, which may be binary: for log
// lines and errors about frames from sockets. Header-only; used by zmq_radio and the distributed tools.
#include <cstddef>
#include <string>
#include <string_view>

namespace demir::comms {

// Bytes outside printable ASCII become \xNN; past `max` bytes the rest is shown as "...".
inline std::string printable(std::string_view id, std::size_t max = std::string_view::npos) {
  std::string out;
  for (unsigned char c : id.substr(0, max)) {
    if (c >= 0x20 && c < 0x7f) {
      out += static_cast<char>(c);
    } else {
      static const char* hex = "0123456789abcdef";
      out += "\\x";
      out += hex[c >> 4];
      out += hex[c & 15];
    }
  }
  if (id.size() > max) out += "...";
  return out;
}

}  // namespace demir::comms
