#pragma once
// The plugin boundary: every call from the kernel into a plugin object goes through a
// kernel-made wrapper of the kind's interface, which turns whatever the plugin throws into an
// exception the kernel owns (bad input copied as InputError(s), anything else a PluginFailure
// naming the plugin and the call). An exception whose type, vtable or destructor lives in a
// plugin's library would crash whoever handles it after that library is unloaded; and without
// the wrapper nobody could say which plugin failed.
#include <demir/plugin/plugin.hpp>

#include <memory>
#include <string>

namespace demir::detail {

// `made` (a plugin object of `kind`, created by plugin `id`) behind its kind's wrapper.
std::shared_ptr<Plugin> guard_plugin(plugin::Kind kind, const std::string& id, std::shared_ptr<Plugin> made);

// Inside a catch handler: rethrows the exception in flight as one the kernel owns.
[[noreturn]] void rethrow_from_plugin(const std::string& kind, const std::string& id, const char* call);

}  // namespace demir::detail
