#include "support/radio_conditions.hpp"

#include <yaml-cpp/yaml.h>

#include <sstream>

namespace demir::test {

std::string RadioConditions::label() const {
  std::ostringstream s;
  s << "latency " << latency << " s, jitter " << jitter << " s, loss " << loss << ", dup " << duplicate;
  if (range > 0) s << ", range " << range << " diagonal";
  return s.str();
}

RunConfig on_radio(RunConfig config, const RadioConditions& c) {
  YAML::Node node = config.transport.id == "zmq_radio" && config.transport.params.is_map()
                        ? YAML::Load(config.transport.params.dump())
                        : YAML::Node(YAML::NodeType::Map);
  node["latency"] = c.latency;
  node["jitter"] = c.jitter;
  node["loss"] = c.loss;
  node["duplicate"] = c.duplicate;
  if (c.range > 0) node["range"] = c.range * config.mission.scenario.arena.norm();
  // loss_at_range would scale a loss of 0 up to its own value: the condition is the loss.
  if (node["loss_at_range"]) node.remove("loss_at_range");
  config.transport.id = "zmq_radio";
  config.transport.params = Params(node, "radio conditions");
  return config;
}

}  // namespace demir::test
