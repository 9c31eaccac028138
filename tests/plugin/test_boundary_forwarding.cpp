// The loader hands out every plugin object behind a guard (framework/src/plugin/
// plugin_boundary.cpp) that must forward each virtual of its interface. A virtual with a
// default body that the guard forgets compiles, and then silently answers the default for
// every plugin: it happened twice (max_delivery_delay, can_begin). This test reads the
// interface headers and the guards and asserts that every virtual is overridden by its guard.
#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>

namespace {

std::string read(const std::string& path) {
  std::ifstream f(path);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

// The body of `class NAME ... { ... };` in `text`, braces matched; "" when absent.
std::string class_body(const std::string& text, const std::string& name) {
  const std::regex head("class\\s+(DEMIR_API\\s+)?" + name + "\\b[^;{]*\\{");
  std::smatch m;
  if (!std::regex_search(text, m, head)) return {};
  std::size_t i = static_cast<std::size_t>(m.position(0) + m.length(0));
  const std::size_t from = i;
  for (int depth = 1; i < text.size() && depth > 0; ++i) depth += text[i] == '{' ? 1 : text[i] == '}' ? -1 : 0;
  return text.substr(from, i - from);
}

// Names of the virtual member functions declared in a class body (destructors left out).
std::set<std::string> virtuals(const std::string& body) {
  std::set<std::string> names;
  const std::regex decl("virtual\\s+[^;{(]*?(~?\\w+)\\s*\\(");
  for (auto it = std::sregex_iterator(body.begin(), body.end(), decl); it != std::sregex_iterator(); ++it)
    if ((*it)[1].str()[0] != '~') names.insert((*it)[1].str());
  return names;
}

// Names of the member functions a class body overrides.
std::set<std::string> overrides(const std::string& body) {
  std::set<std::string> names;
  const std::regex decl("(\\w+)\\s*\\([^()]*\\)\\s*(const\\s*)?override");
  for (auto it = std::sregex_iterator(body.begin(), body.end(), decl); it != std::sregex_iterator(); ++it)
    names.insert((*it)[1].str());
  return names;
}

std::set<std::string> missing(const std::string& interface_body, const std::string& guard_body) {
  std::set<std::string> out;
  const auto have = overrides(guard_body);
  for (const auto& v : virtuals(interface_body))
    if (!have.count(v)) out.insert(v);
  return out;
}

std::string joined(const std::set<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

struct Pair {
  const char* header;
  const char* interface;
  const char* guard;
};

constexpr Pair kPairs[] = {
    {"task_type.hpp", "TaskType", "GuardedTaskType"},
    {"task_type.hpp", "TaskExecution", "GuardedExecution"},
    {"cost_function.hpp", "CostFunction", "GuardedCostFunction"},
    {"tie_break_rule.hpp", "TieBreakRule", "GuardedTieBreakRule"},
    {"transport.hpp", "Transport", "GuardedTransport"},
    {"world_model.hpp", "WorldModel", "GuardedWorldModel"},
};

TEST(PluginBoundary, EveryGuardForwardsEveryVirtualOfItsInterface) {
  const std::string guards = read(DEMIR_SOURCE_DIR "/framework/src/plugin/plugin_boundary.cpp");
  ASSERT_FALSE(guards.empty());
  for (const auto& p : kPairs) {
    const std::string header = read(std::string(DEMIR_SOURCE_DIR "/framework/include/demir/interfaces/") + p.header);
    const std::string interface = class_body(header, p.interface), guard = class_body(guards, p.guard);
    ASSERT_FALSE(interface.empty()) << "no class " << p.interface << " in " << p.header;
    ASSERT_FALSE(guard.empty()) << "no class " << p.guard << " in plugin_boundary.cpp";
    EXPECT_FALSE(virtuals(interface).empty()) << p.interface;
    EXPECT_EQ(joined(missing(interface, guard)), "")
        << p.guard << " does not forward these virtuals of " << p.interface
        << ": every plugin would answer their default bodies";
  }
}

// The check itself can fail: an interface with one more defaulted virtual than its guard.
TEST(PluginBoundary, CheckFindsAVirtualTheGuardForgets) {
  const std::string interface = class_body(R"(
class DEMIR_API Radio : public Plugin {
 public:
  virtual void send(const Envelope& message) = 0;
  [[nodiscard]] virtual double max_delivery_delay() const { return 0.0; }
  virtual bool inject_raw(const std::string& robot,
                          const std::string& bytes) { return false; }
  virtual ~Radio();
};)", "Radio");
  const std::string guard = class_body(R"(
class GuardedRadio final : public Radio {
 public:
  void send(const Envelope& message) override { inner_->send(message); }
  bool inject_raw(const std::string& robot,
                  const std::string& bytes) override { return inner_->inject_raw(robot, bytes); }
};)", "GuardedRadio");
  EXPECT_EQ(joined(virtuals(interface)), "inject_raw, max_delivery_delay, send");
  EXPECT_EQ(joined(missing(interface, guard)), "max_delivery_delay");
}

}  // namespace
