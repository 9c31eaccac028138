// Mission and run-config files (load_yaml_string, then parse_mission or parse_run_config, as
// `demir validate` and `demir run` read them). Bad input must be refused with InputError or
// InputErrors carrying a message; any other exception, a crash or a sanitizer report is a finding.
#include "fuzz_check.hpp"

#include <demir/config/run_config.hpp>

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace {

// The input is named as a file of configs/ (CMakeLists.txt), so `mission: ../missions/warmup.yaml`
// loads a real mission whatever folder the fuzzer runs in. Files are only ever read.
const std::string kName = DEMIR_FUZZ_CONFIG_DIR "/fuzz-input.yaml";

// What the rest of demir relies on once a mission is accepted: ids are indexed and the
// precedence graph is acyclic, every task after all of its predecessors in the order.
void check_accepted(const demir::Mission& m) {
  const auto& order = m.topological_order();
  DEMIR_FUZZ_CHECK(order.size() == m.size());
  std::vector<std::size_t> position(m.size(), m.size());
  for (std::size_t k = 0; k < order.size(); ++k) {
    DEMIR_FUZZ_CHECK(order[k] >= 0 && static_cast<std::size_t>(order[k]) < m.size());
    position[static_cast<std::size_t>(order[k])] = k;
  }
  for (std::size_t i = 0; i < m.size(); ++i) {
    DEMIR_FUZZ_CHECK(m.find(m.tasks()[i].id) == static_cast<int>(i));
    for (const int p : m.predecessors()[i]) DEMIR_FUZZ_CHECK(position[static_cast<std::size_t>(p)] < position[i]);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const YAML::Node root = demir::load_yaml_string(text, kName);
    const demir::Params params(root, kName);
    if (demir::detect_input_kind(root) == demir::InputKind::run_config) {
      const demir::RunConfig c = demir::parse_run_config(params);
      DEMIR_FUZZ_CHECK(c.time_step > 0 && c.time_step <= c.time_limit);
      check_accepted(c.mission);
    } else {
      check_accepted(demir::parse_mission(params));
    }
  } catch (const demir::InputError& e) {
    DEMIR_FUZZ_CHECK(!e.message().empty());
  } catch (const demir::InputErrors& e) {
    DEMIR_FUZZ_CHECK(!e.errors().empty());
    for (const auto& err : e.errors()) DEMIR_FUZZ_CHECK(!err.message().empty());
  }
  return 0;
}
