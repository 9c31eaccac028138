#include <demir/sim/agent_endpoint.hpp>

namespace demir::sim {

AgentEndpoint::~AgentEndpoint() = default;

}  // namespace demir::sim
