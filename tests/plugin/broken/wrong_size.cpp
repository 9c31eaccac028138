// A plugin whose Info struct has another layout than this demir's.
#include <demir/sdk/register.hpp>

namespace {
demir::Plugin* create(const demir::Params&) { return nullptr; }
void check(const demir::Params&) {}
const demir::plugin::Info info{demir::plugin::kAbiVersion, sizeof(demir::plugin::Info) + 8,
                               demir::plugin::Kind::tie_break_rule, "wrong-size", "1.0.0", "info of the wrong size",
                               "", DEMIR_VERSION_STRING, &create, &check};
const demir::plugin::Info* get() { return &info; }
}  // namespace
BOOST_DLL_ALIAS(get, demir_plugin_info)
