#pragma once
// Encodes messages to bytes and back. A frame is the protobuf WireMessage followed by a
// 4-byte little-endian CRC-32 of it: protobuf alone would accept a message cut at a field
// boundary as a valid, shorter message, the checksum makes truncation detectable.
#include <demir/core/export.hpp>
#include <demir/protocol/message.hpp>

#include <optional>
#include <string>
#include <string_view>

namespace demir::protocol {

struct Decoded {
  std::optional<Message> message;  // set on success
  std::string error;               // why it was refused, when message is empty
  explicit operator bool() const { return message.has_value(); }
};

DEMIR_API std::string encode(const Message& message);
// Refuses, with a reason: oversized, truncated or corrupted (checksum), not protobuf, unknown
// protocol version, no body, no sender, non-finite numbers.
DEMIR_API Decoded decode(std::string_view bytes);

}  // namespace demir::protocol
