// A plugin built against a future demir: its handshake names ABI version 99.
#include <demir/sdk/register.hpp>

namespace {
demir::Plugin* create(const demir::Params&) { return nullptr; }
void check(const demir::Params&) {}
const demir::plugin::Info info{99, sizeof(demir::plugin::Info), demir::plugin::Kind::tie_break_rule,
                               "wrong-abi", "1.0.0", "handshake with a wrong ABI version", "", "9.9.9", &create, &check};
const demir::plugin::Info* get() { return &info; }
}  // namespace
BOOST_DLL_ALIAS(get, demir_plugin_info)
