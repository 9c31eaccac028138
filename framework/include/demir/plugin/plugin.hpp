#pragma once
// The one generic plugin mechanism under every kind. A plugin library exports exactly one
// symbol, `demir_plugin_info` (through Boost.DLL), returning an Info whose first two fields are
// a stable handshake: the loader reads them before it trusts anything else.
#include <demir/core/export.hpp>

#include <cstdint>
#include <string>

namespace demir {

class Params;

// Base of every object a plugin makes. The loader hands them out as shared_ptrs that keep the
// plugin's library loaded for as long as the object lives.
class DEMIR_API Plugin {
 public:
  virtual ~Plugin();
  Plugin() = default;
  Plugin(const Plugin&) = delete;
  Plugin& operator=(const Plugin&) = delete;
};

namespace plugin {
inline namespace v1 {

// Bumped whenever Info, Plugin or any kind's interface changes incompatibly.
// 2: TaskExecution::restore(), ExecutionContext::capacity(), Progress::capacity_delta.
// 3: Envelope::payload is a shared Payload; Mission's id index is an IdIndex.
// 4: TransportEnvironment::placement(). 5: Transport::receive_view().
// 6: Info::validate_params; TaskType::world_needs() and WorldFeatures.
// 7: Transport::max_delivery_delay(). 8: TaskType::can_begin(). 9: Transport::range().
inline constexpr std::uint32_t kAbiVersion = 9;

enum class Kind : std::uint32_t {
  task_type = 1,
  cost_function = 2,
  tie_break_rule = 3,
  transport = 4,
  world_model = 5,
};
DEMIR_API const char* to_string(Kind kind);
DEMIR_API bool parse_kind(const std::string& name, Kind& out);

using Factory = Plugin* (*)(const Params& params);
// Checks a parameter block as the factory would, building nothing (no engine, socket or world):
// what `demir validate` calls, and the loader before every factory call. Throws
// demir::InputError at the offending key.
using ParamsCheck = void (*)(const Params& params);

struct Info {
  std::uint32_t abi_version;  // kAbiVersion the plugin was built with; must stay first
  std::uint32_t info_size;    // sizeof(Info) the plugin was built with; must stay second
  Kind kind;
  const char* id;              // e.g. "gpr"; what configs name
  const char* version;         // the plugin's own version, e.g. "1.0.0"
  const char* description;     // one line
  const char* example_yaml;    // a YAML block with every parameter, its unit and its default
  const char* demir_version;   // version of the SDK it was built against
  Factory create;              // may throw demir::InputError for bad parameters
  ParamsCheck validate_params;  // the class's static validate_params()
};

inline constexpr const char* kInfoSymbol = "demir_plugin_info";

}  // namespace v1
}  // namespace plugin
}  // namespace demir
