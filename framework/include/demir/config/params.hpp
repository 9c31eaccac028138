#pragma once
// Params is how the kernel and every plugin read a block of YAML: typed getters with defaults
// and units, and errors that name FILE:LINE:COLUMN and what was expected. A plugin declares
// the keys it knows with `allow()` so a typo is refused with the nearest valid key suggested.
#include <demir/core/error.hpp>
#include <demir/core/geometry.hpp>

#include <yaml-cpp/yaml.h>

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace demir {

class DEMIR_API Params {
 public:
  Params() = default;  // an empty block: every getter returns its default
  Params(YAML::Node node, std::string file);

  [[nodiscard]] bool has(const std::string& key) const;
  [[nodiscard]] bool empty() const;
  [[nodiscard]] bool is_map() const;
  [[nodiscard]] bool is_sequence() const;
  [[nodiscard]] std::size_t size() const;
  // What this node is, for messages: "a mapping", "a list", "a scalar", "null" or "nothing".
  [[nodiscard]] const char* kind() const;

  // Physical quantities: finite, and >= 0 unless `allow_negative`. `unit` only appears in messages.
  [[nodiscard]] double number(const std::string& key, double fallback, const char* unit = "",
                              bool allow_negative = false) const;
  [[nodiscard]] double required_number(const std::string& key, const char* unit = "",
                                       bool allow_negative = false) const;
  [[nodiscard]] long integer(const std::string& key, long fallback) const;
  [[nodiscard]] long required_integer(const std::string& key) const;
  [[nodiscard]] std::string string(const std::string& key, const std::string& fallback) const;
  [[nodiscard]] std::string required_string(const std::string& key) const;
  [[nodiscard]] bool boolean(const std::string& key, bool fallback) const;
  [[nodiscard]] std::vector<std::string> strings(const std::string& key) const;  // scalar or list
  [[nodiscard]] std::optional<Vec2> vec2(const std::string& key) const;          // [x, y] metres
  [[nodiscard]] Vec2 required_vec2(const std::string& key) const;

  [[nodiscard]] Params child(const std::string& key) const;  // empty Params when absent
  [[nodiscard]] Params at(std::size_t index) const;           // element of a sequence
  [[nodiscard]] std::vector<std::string> keys() const;        // in file order

  // This node read as a value (for sequences of scalars and the like).
  [[nodiscard]] double as_number(const char* unit = "", bool allow_negative = false) const;
  [[nodiscard]] std::string as_string() const;
  [[nodiscard]] Vec2 as_vec2() const;

  // Refuses any key not in `known` (with the nearest known key suggested).
  void allow(const std::vector<std::string>& known) const;
  // Every key not in `known`, one error each (what allow() throws first), so a loader can
  // report them all at once. Also refuses a block that is not a mapping.
  [[nodiscard]] std::vector<InputError> unknown_keys(const std::vector<std::string>& known) const;

  [[nodiscard]] SourceLocation location() const;                        // of this block
  [[nodiscard]] SourceLocation location(const std::string& key) const;  // of key's value
  [[nodiscard]] const std::string& file() const { return file_; }
  [[nodiscard]] const YAML::Node& node() const { return node_; }
  [[nodiscard]] std::string dump() const;  // the block as YAML text

  [[noreturn]] void fail(const std::string& key, const std::string& message) const;
  [[noreturn]] void fail(const std::string& message) const;

 private:
  [[nodiscard]] YAML::Node value(const std::string& key) const;
  YAML::Node node_;
  std::string file_;
  // Numbers and points already read, by key: a task's relinfo is read by its cost function at
  // every decision of every robot, and a yaml-cpp lookup plus conversion costs microseconds.
  // Shared by copies (they share the node, which is never written after loading); locked.
  struct Memo;
  std::shared_ptr<Memo> memo_;
};

}  // namespace demir
