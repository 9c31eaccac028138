#pragma once
// Dense indices of ids (tasks, robots). Agents look an id up for nearly every message they
// handle (sender, task, coalition members), on big teams millions of times a run, so this is a
// flat open-addressing table with FNV-1a, not std::unordered_map's hash, modulo and node chase.
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace demir {

class IdIndex {
 public:
  // Gives `id` the next index (0, 1, ...); false, adding nothing, when it already has one.
  bool add(const std::string& id) {
    if (find(id) >= 0) return false;
    ids_.push_back(id);
    if (slots_.size() < 2 * ids_.size()) rehash(4 * ids_.size());
    else place(static_cast<int>(ids_.size() - 1));
    return true;
  }
  // The index of `id`, or -1.
  [[nodiscard]] int find(std::string_view id) const {
    if (slots_.empty()) return -1;
    const std::size_t mask = slots_.size() - 1;
    const std::uint64_t h = hash(id);
    const std::uint64_t head = head_of(id);
    for (std::size_t s = h & mask;; s = (s + 1) & mask) {
      const Slot& slot = slots_[s];
      if (slot.index < 0) return -1;
      // Ids are short: length and first eight bytes decide without a memcmp call.
      if (slot.size == id.size() && slot.head == head &&
          (id.size() <= 8 || ids_[static_cast<std::size_t>(slot.index)] == id))
        return slot.index;
    }
  }
  [[nodiscard]] const std::string& id(int index) const { return ids_[static_cast<std::size_t>(index)]; }
  [[nodiscard]] std::size_t size() const { return ids_.size(); }
  void clear() { ids_.clear(), slots_.clear(); }

 private:
  struct Slot {
    int index{-1};  // -1 = empty
    std::uint32_t size{0};
    std::uint64_t head{0};  // the first eight bytes, zero-padded
  };
  static std::uint64_t head_of(std::string_view s) {
    std::uint64_t h = 0;
    for (std::size_t i = 0; i < s.size() && i < 8; ++i) h |= std::uint64_t{static_cast<unsigned char>(s[i])} << (8 * i);
    return h;
  }
  static std::uint64_t hash(std::string_view s) {
    std::uint64_t h = 14695981039346656037ull;
    for (const char c : s) h = (h ^ static_cast<unsigned char>(c)) * 1099511628211ull;
    return h ^ (h >> 29);  // FNV's low bits are weak for short keys; the mask takes low bits
  }
  void rehash(std::size_t at_least) {
    std::size_t n = 16;
    while (n < at_least) n *= 2;
    slots_.assign(n, Slot{});
    for (std::size_t i = 0; i < ids_.size(); ++i) place(static_cast<int>(i));
  }
  void place(int index) {
    const std::string& id = ids_[static_cast<std::size_t>(index)];
    const std::size_t mask = slots_.size() - 1;
    std::size_t s = hash(id) & mask;
    while (slots_[s].index >= 0) s = (s + 1) & mask;
    slots_[s] = Slot{index, static_cast<std::uint32_t>(id.size()), head_of(id)};
  }
  std::vector<std::string> ids_;
  std::vector<Slot> slots_;  // power-of-two size, at most half full
};

}  // namespace demir
