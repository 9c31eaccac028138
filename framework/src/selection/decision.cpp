#include <demir/selection/decision.hpp>

namespace demir::selection {

const char* to_string(DecisionKind k) {
  switch (k) {
    case DecisionKind::continue_current: return "continue_current";
    case DecisionKind::begin_directly: return "begin_directly";
    case DecisionKind::auction: return "auction";
    case DecisionKind::join: return "join";
    case DecisionKind::idle: return "idle";
  }
  return "?";
}

}  // namespace demir::selection
