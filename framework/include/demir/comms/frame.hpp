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

// A decoded frame whose ids and payload point into the bytes it was read from.
struct FrameView {
  FrameKind kind{FrameKind::data};
  std::uint64_t seq{0};
  double time{0.0};
  std::string_view from, to, payload;
};

// Appends the encoded frame to `out`. Ids longer than kMaxRobotIdSize are refused (InputError).
DEMIR_API void encode(const Frame& frame, std::string& out);
DEMIR_API std::string encode(const Frame& frame);

// Appends a frame without building a Frame first (ids and payload are copied once).
DEMIR_API void encode(FrameKind kind, std::uint64_t seq, double time, std::string_view from, std::string_view to,
                      std::string_view payload, std::string& out);

// The frame at the start of `bytes` (several frames may be sent back to back in one message);
// `size` is set to its length in bytes. nullopt with `why` as for decode(), except that bytes
// after the frame are left for the next call.
DEMIR_API std::optional<FrameView> decode_prefix(std::string_view bytes, std::size_t max_payload, std::string& why,
                                                 std::size_t& size);

// The frame in `bytes`, or nullopt with `why` set: truncated, oversized (payload above
// `max_payload`), unknown version, bad magic, bad kind, trailing bytes, non-finite time.
DEMIR_API std::optional<Frame> decode(std::string_view bytes, std::size_t max_payload, std::string& why);

}  // namespace demir::comms
