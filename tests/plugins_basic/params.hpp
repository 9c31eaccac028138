#pragma once
// Small builders for the plugin tests: Params from inline YAML, as a config file would give
// them, and motion commands.
#include <demir/config/params.hpp>
#include <demir/interfaces/world_model.hpp>

#include <string>

namespace demir::test {

inline Params yaml(const std::string& text) { return Params(YAML::Load(text), "test.yaml"); }

inline RobotCommand drive(double linear, double angular) {
  RobotCommand c;
  c.linear = linear;
  c.angular = angular;
  return c;
}

}  // namespace demir::test
