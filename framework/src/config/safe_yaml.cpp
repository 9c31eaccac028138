// load_yaml_file / load_yaml_string: every YAML file demir reads goes through here.
// yaml-cpp shares aliased nodes, so a "billion laughs" file is small in memory, but any walk
// over it (validation, dump, a plugin iterating a list) visits every expansion. We therefore
// replay the parser's events first, counting the size the document would have with every alias
// expanded, and refuse it before a node is built. The same pass refuses duplicate keys (yaml-cpp
// keeps both and silently reads the first), keys that are not plain names, and recursive aliases.
#include <demir/config/run_config.hpp>
#include <demir/core/input_file.hpp>

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/parser.h>

#include <limits>
#include <sstream>
#include <unordered_map>

namespace demir {

namespace {

// Far above any real mission (a few thousand nodes), far below what hurts.
constexpr std::uint64_t kMaxExpandedNodes = 1'000'000;
// A mission or config is kilobytes; refuse anything that cannot be one before reading it whole.
constexpr std::uintmax_t kMaxFileBytes = 64ull << 20;

// The offset of the first byte that is not part of valid UTF-8, or npos.
std::size_t invalid_utf8(const std::string& s) {
  std::size_t i = 0;
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
  while (i < s.size()) {
    const unsigned char c = byte(i);
    std::size_t n = 0;
    std::uint32_t cp = 0;
    if (c < 0x80) { ++i; continue; }
    if ((c & 0xE0) == 0xC0) { n = 1; cp = c & 0x1F; }
    else if ((c & 0xF0) == 0xE0) { n = 2; cp = c & 0x0F; }
    else if ((c & 0xF8) == 0xF0) { n = 3; cp = c & 0x07; }
    else return i;
    for (std::size_t k = 1; k <= n; ++k) {
      if (i + k >= s.size() || (byte(i + k) & 0xC0) != 0x80) return i;
      cp = (cp << 6) | (byte(i + k) & 0x3F);
    }
    // Overlong forms, surrogates and code points past U+10FFFF are not UTF-8 either.
    static constexpr std::uint32_t kMin[] = {0, 0x80, 0x800, 0x10000};
    if (cp < kMin[n] || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) return i;
    i += n + 1;
  }
  return std::string::npos;
}
bool valid_utf8(const std::string& s) { return invalid_utf8(s) == std::string::npos; }

// Binary junk is refused before the parser sees it, so no message quotes a stray byte.
void require_utf8(const std::string& text, const std::string& name) {
  const std::size_t bad = invalid_utf8(text);
  if (bad == std::string::npos) return;
  int line = 1;
  std::size_t line_start = 0;
  for (std::size_t i = 0; i < bad; ++i)
    if (text[i] == '\n') ++line, line_start = i + 1;
  throw InputError(SourceLocation{name, line, static_cast<int>(bad - line_start) + 1},
                   "text is not valid UTF-8; expected UTF-8 text");
}

SourceLocation at(const std::string& file, const YAML::Mark& m) {
  if (m.line < 0) return {file, 0, 0};
  return {file, m.line + 1, m.column + 1};
}

class ExpansionGuard final : public YAML::EventHandler {
 public:
  explicit ExpansionGuard(std::string file) : file_(std::move(file)) {}

  void OnDocumentStart(const YAML::Mark& mark) override {
    if (++documents_ > 1)
      throw InputError(at(file_, mark), "more than one YAML document ('---'); expected exactly one");
  }
  void OnDocumentEnd() override {}

  void OnNull(const YAML::Mark& mark, YAML::anchor_t anchor) override { leaf(mark, anchor, nullptr); }
  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor, const std::string& value) override {
    leaf(mark, anchor, &value);
  }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t anchor) override {
    aliases_ = true;
    child(mark, nullptr);
    const auto it = sizes_.find(anchor);
    // yaml-cpp has resolved the name; an anchor with no size yet is one still open around us.
    if (it == sizes_.end())
      throw InputError(at(file_, mark), "alias refers to a node that contains it (a recursive structure)");
    add(it->second, mark);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                       YAML::EmitterStyle::value) override {
    open(mark, anchor, false);
  }
  void OnSequenceEnd() override { close(); }
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor, YAML::EmitterStyle::value) override {
    open(mark, anchor, true);
  }
  void OnMapEnd() override { close(); }

 private:
  struct Frame {
    YAML::anchor_t anchor;
    std::uint64_t start;
    bool map;
    bool expect_key{true};
    std::unordered_map<std::string, YAML::Mark> keys;
  };

  // Every node is a key or a value in its parent map, or an element of its parent list.
  void child(const YAML::Mark& mark, const std::string* scalar) {
    if (stack_.empty() || !stack_.back().map) return;
    Frame& f = stack_.back();
    // Readers look keys up by name; a list, mapping, alias or null as a key has none.
    if (f.expect_key && !scalar)
      throw InputError(at(file_, mark), "a mapping key must be a plain name, not a list, mapping, alias or null");
    if (f.expect_key) {
      const auto [it, fresh] = f.keys.emplace(*scalar, mark);
      if (!fresh)
        throw InputError(at(file_, mark), "duplicate key '" + *scalar + "' (first at line " +
                                              std::to_string(it->second.line + 1) + ", column " +
                                              std::to_string(it->second.column + 1) + ")");
    }
    f.expect_key = !f.expect_key;
  }
  void add(std::uint64_t n, const YAML::Mark& mark) {
    total_ = (n > std::numeric_limits<std::uint64_t>::max() - total_) ? std::numeric_limits<std::uint64_t>::max()
                                                                        : total_ + n;
    if (total_ <= kMaxExpandedNodes) return;
    const std::string limit = std::to_string(kMaxExpandedNodes);
    if (!aliases_)
      throw InputError(at(file_, mark), "document too large (more than " + limit + " nodes; expected a smaller document)");
    throw InputError(at(file_, mark), "alias expansion too large (more than " + limit +
                                          " nodes once aliases are expanded); refusing a 'billion laughs' document");
  }
  void leaf(const YAML::Mark& mark, YAML::anchor_t anchor, const std::string* value) {
    // Ids and names travel in protobuf strings, which must be UTF-8: refuse here, with a
    // location, rather than have the wire refuse every message of a robot later.
    if (value && !valid_utf8(*value))
      throw InputError(at(file_, mark), "text is not valid UTF-8; expected UTF-8 text");
    child(mark, value);
    add(1, mark);
    if (anchor != YAML::NullAnchor) sizes_[anchor] = 1;
  }
  void open(const YAML::Mark& mark, YAML::anchor_t anchor, bool map) {
    child(mark, nullptr);
    add(1, mark);
    stack_.push_back(Frame{anchor, total_ - 1, map, true, {}});
  }
  void close() {
    if (stack_.empty()) return;
    const Frame& f = stack_.back();
    if (f.anchor != YAML::NullAnchor) sizes_[f.anchor] = total_ - f.start;
    stack_.pop_back();
  }

  std::string file_;
  int documents_{0};
  bool aliases_{false};  // the limit is blamed on aliases only when there are some
  std::uint64_t total_{0};
  std::vector<Frame> stack_;
  std::unordered_map<YAML::anchor_t, std::uint64_t> sizes_;
};

const char* type_name(const YAML::Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Scalar: return "a scalar";
    case YAML::NodeType::Sequence: return "a list";
    default: return "something else";
  }
}

}  // namespace

YAML::Node load_yaml_string(const std::string& text, const std::string& name) {
  require_utf8(text, name);
  YAML::Node root;
  try {
    {
      std::istringstream in(text);
      YAML::Parser parser(in);
      ExpansionGuard guard(name);
      while (parser.HandleNextDocument(guard)) {
      }
    }
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(at(name, e.mark), "not valid YAML: " + e.msg);
  }
  if (!root.IsDefined() || root.IsNull())
    throw InputError(SourceLocation{name, 0, 0}, "empty document; expected a mapping with keys such as "
                                                 "'tasks' (a mission) or 'mission' and 'team' (a run config)");
  if (!root.IsMap())
    throw InputError(at(name, root.Mark()), std::string("expected a mapping of keys at the top level, found ") +
                                                type_name(root));
  return root;
}

YAML::Node load_yaml_file(const std::string& path) { return load_yaml_string(read_input_file(path, kMaxFileBytes), path); }

}  // namespace demir
