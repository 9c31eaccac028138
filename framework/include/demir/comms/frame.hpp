#pragma once
// The radio's wire frame (docs/transport.md): a fixed little-endian header, then the sender id,
// the receiver id and the payload. Socket-free, so any process that speaks the radio (the
// ZeroMQ plugin, a future `demir world`) encodes and checks frames the same way.
#include <demir/core/export.hpp>

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace demir::comms {

inline constexpr std::uint8_t kFrameVersion = 1;
inline constexpr std::size_t kFrameHeaderSize = 28;
inline constexpr std::size_t kMaxRobotIdSize = 255;

enum class FrameKind : std::uint8_t {
  data = 1,      // robot -> radio: `time` is the simulated send time
  delivery = 2,  // radio -> robot: `time` is the simulated time it may be taken
  hello = 3,     // robot -> radio, once on connecting, so the radio knows it can be reached
};

struct Frame {
  FrameKind kind{FrameKind::data};
  std::uint64_t seq{0};  // the sender's sequence number, from 0
  double time{0.0};      // s, simulated
  std::string from;      // sender robot id
  std::string to;        // receiver robot id; "" = broadcast
  std::string payload;
};

// Appends the encoded frame to `out`. Ids longer than kMaxRobotIdSize are refused (InputError).
DEMIR_API void encode(const Frame& frame, std::string& out);
DEMIR_API std::string encode(const Frame& frame);

// The frame in `bytes`, or nullopt with `why` set: truncated, oversized (payload above
// `max_payload`), unknown version, bad magic, bad kind, trailing bytes, non-finite time.
DEMIR_API std::optional<Frame> decode(std::string_view bytes, std::size_t max_payload, std::string& why);

}  // namespace demir::comms
