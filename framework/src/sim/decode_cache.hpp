#pragma once
// Decodes each payload once per simulation step. A broadcast reaches every robot as the same
// bytes; decoding (checksum, protobuf parse, string copies) per receiver made decoding the
// largest cost of a big team's run. Copies of one send share a buffer (demir::Payload), found by
// address; other equal bytes (a transport with a wire hands each receiver its own) by content,
// so the cache is right for any transport. Entries stay valid until clear().
#include <demir/interfaces/payload.hpp>
#include <demir/protocol/codec.hpp>

#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

namespace demir::sim {

class DecodeCache {
 public:
  // The message `payload` decodes to, or nullptr when it does not decode.
  const protocol::Message* decode(const Payload& payload) {
    if (const auto it = by_buffer_.find(payload.buffer()); it != by_buffer_.end()) return it->second;
    auto it = by_content_.find(payload.str());
    if (it == by_content_.end()) it = by_content_.emplace(payload.str(), protocol::decode(payload).message).first;
    const protocol::Message* m = it->second ? &*it->second : nullptr;
    if (payload.buffer() != nullptr) {
      by_buffer_.emplace(payload.buffer(), m);
      alive_.push_back(payload);  // a freed buffer's address could be reused by another payload
    }
    return m;
  }
  void clear() {
    by_buffer_.clear();
    by_content_.clear();
    alive_.clear();
  }

 private:
  std::unordered_map<const void*, const protocol::Message*> by_buffer_;
  std::unordered_map<std::string, std::optional<protocol::Message>> by_content_;
  std::vector<Payload> alive_;
};

}  // namespace demir::sim
