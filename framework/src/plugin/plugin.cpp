#include <demir/interfaces/cost_function.hpp>
#include <demir/interfaces/task_type.hpp>
#include <demir/interfaces/tie_break_rule.hpp>
#include <demir/interfaces/transport.hpp>
#include <demir/interfaces/world_model.hpp>
#include <demir/plugin/plugin.hpp>

namespace demir {

// Out-of-line destructors give each interface one home for its vtable: the kernel library.
Plugin::~Plugin() = default;
TaskType::~TaskType() = default;
CostFunction::~CostFunction() = default;
TieBreakRule::~TieBreakRule() = default;
Transport::~Transport() = default;
WorldModel::~WorldModel() = default;

namespace plugin {
inline namespace v1 {

const char* to_string(Kind kind) {
  switch (kind) {
    case Kind::task_type: return "task_type";
    case Kind::cost_function: return "cost_function";
    case Kind::tie_break_rule: return "tie_break_rule";
    case Kind::transport: return "transport";
    case Kind::world_model: return "world_model";
  }
  return "unknown";
}

bool parse_kind(const std::string& name, Kind& out) {
  for (Kind k : {Kind::task_type, Kind::cost_function, Kind::tie_break_rule, Kind::transport, Kind::world_model})
    if (name == to_string(k)) {
      out = k;
      return true;
    }
  return false;
}

}  // namespace v1
}  // namespace plugin
}  // namespace demir
