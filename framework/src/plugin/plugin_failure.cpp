#include <demir/plugin/plugin_failure.hpp>

namespace demir {

PluginFailure::PluginFailure(const std::string& kind, const std::string& id, const std::string& call,
                             const std::string& what)
    : std::runtime_error(kind + " plugin '" + id + "' failed in " + call + ": " + what), kind_(kind), id_(id),
      call_(call) {}

PluginFailure::~PluginFailure() = default;

}  // namespace demir
