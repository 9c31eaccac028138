#pragma once
// Decodes each payload once per simulation step, and resolves its ids once (agent::MessageIds).
// A broadcast reaches every robot as the same bytes; decoding (checksum, protobuf parse, string
// copies) and looking its ids up per receiver made them the largest costs of a big team's run.
// Copies of one send share a buffer (demir::Payload), found by address; other equal bytes (a
// transport with a wire hands each receiver its own) by content, so the cache is right for any
// transport. Entries stay valid until clear().
#include <demir/agent/message_ids.hpp>
#include <demir/interfaces/payload.hpp>
#include <demir/protocol/codec.hpp>

#include <deque>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace demir::sim {

class DecodeCache {
 public:
  // `team`, `mission`: what the ids are resolved against (team null: not resolved).
  DecodeCache(const IdIndex* team, const Mission& mission) : team_(team), mission_(mission) {}

  // What `payload` decodes to (message null when it does not decode).
  agent::Delivery decode(const Payload& payload) {
    if (const auto it = by_buffer_.find(payload.buffer()); it != by_buffer_.end()) return it->second;
    // Keyed by a view of the payload's own bytes, kept alive below.
    auto it = by_content_.find(payload.str());
    if (it == by_content_.end()) it = by_content_.emplace(payload.str(), entry(payload)).first;
    alive_.push_back(payload);  // its bytes key by_content_; a freed buffer's address could be reused
    if (payload.buffer() != nullptr) by_buffer_.emplace(payload.buffer(), it->second);
    return it->second;
  }
  void clear() {
    by_buffer_.clear();
    by_content_.clear();
    alive_.clear();
    used_ = 0;
  }

 private:
  struct Entry {
    protocol::Message message;
    agent::MessageIds ids;
  };
  agent::Delivery entry(const Payload& payload) {
    auto d = protocol::decode(payload);
    if (!d.message) return {};
    // Entries are reused across steps: their vectors keep their capacity.
    if (used_ == entries_.size()) entries_.emplace_back();
    Entry& e = entries_[used_++];
    e.message = std::move(*d.message);
    if (!team_) return {&e.message};
    agent::resolve(e.message, *team_, mission_, e.ids);
    return {&e.message, &e.ids};
  }

  const IdIndex* team_;
  const Mission& mission_;
  std::unordered_map<const void*, agent::Delivery> by_buffer_;
  std::unordered_map<std::string_view, agent::Delivery> by_content_;
  std::vector<Payload> alive_;
  std::deque<Entry> entries_;  // stable addresses
  std::size_t used_{0};
};

}  // namespace demir::sim
