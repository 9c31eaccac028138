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
    for (std::size_t s = hash(id) & mask;; s = (s + 1) & mask) {
      const int i = slots_[s];
      if (i < 0) return -1;
      if (ids_[static_cast<std::size_t>(i)] == id) return i;
    }
  }
  [[nodiscard]] const std::string& id(int index) const { return ids_[static_cast<std::size_t>(index)]; }
  [[nodiscard]] std::size_t size() const { return ids_.size(); }
  void clear() { ids_.clear(), slots_.clear(); }

 private:
  static std::uint64_t hash(std::string_view s) {
    std::uint64_t h = 14695981039346656037ull;
    for (const char c : s) h = (h ^ static_cast<unsigned char>(c)) * 1099511628211ull;
    return h ^ (h >> 29);  // FNV's low bits are weak for short keys; the mask takes low bits
  }
  void rehash(std::size_t at_least) {
    std::size_t n = 16;
    while (n < at_least) n *= 2;
    slots_.assign(n, -1);
    for (std::size_t i = 0; i < ids_.size(); ++i) place(static_cast<int>(i));
  }
  void place(int index) {
    const std::size_t mask = slots_.size() - 1;
    std::size_t s = hash(ids_[static_cast<std::size_t>(index)]) & mask;
    while (slots_[s] >= 0) s = (s + 1) & mask;
    slots_[s] = index;
  }
  std::vector<std::string> ids_;
  std::vector<int> slots_;  // power-of-two size, at most half full; -1 = empty
};

}  // namespace demir
