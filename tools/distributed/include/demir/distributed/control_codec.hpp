#pragma once
// The control protocol's frames (control.proto) to bytes and back, and the kernel's structs to
// their protobuf form and back. Decoding refuses, with a reason, what a peer must never make
// the world act on: oversized, not protobuf, unknown version, no body.
#include <demir/agent/agent.hpp>

#include "control.pb.h"

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace demir::distributed {

inline constexpr std::uint32_t kControlVersion = 2;  // 2: the challenge–response join
// A Reply carries one tick's outbox; the kernel caps one agent message at 256 KiB, and an
// outbox of thousands of them is a broken or hostile peer.
inline constexpr std::size_t kMaxControlFrameBytes = 16u * 1024 * 1024;

struct DecodedFrame {
  std::optional<control::Frame> frame;
  std::string error;  // why it was refused, when frame is empty
  explicit operator bool() const { return frame.has_value(); }
};

[[nodiscard]] std::string encode(const control::Frame& frame);  // sets the version
[[nodiscard]] DecodedFrame decode(std::string_view bytes, std::size_t max_bytes = kMaxControlFrameBytes);

void to_proto(const Pose2& in, control::Pose& out);
[[nodiscard]] Pose2 from_proto(const control::Pose& in);
void to_proto(const RobotState& in, control::RobotState& out);
[[nodiscard]] RobotState from_proto(const control::RobotState& in);
void to_proto(const RobotCommand& in, control::RobotCommand& out);
[[nodiscard]] RobotCommand from_proto(const control::RobotCommand& in);
void to_proto(const agent::Event& in, control::Event& out);
[[nodiscard]] agent::Event from_proto(const control::Event& in);

}  // namespace demir::distributed
