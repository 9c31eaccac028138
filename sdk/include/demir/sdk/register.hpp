#pragma once
// Registration macros: one line at namespace scope turns a class into a demir plugin.
//
//   class Gpr final : public demir::TieBreakRule { public: explicit Gpr(const demir::Params&); ... };
//   DEMIR_REGISTER_TIE_BREAK_RULE(Gpr, "gpr", "1.0.0", "Greatest Resource Requirement", R"(tie_break: gpr)")
//
// A library holds one plugin. The class must derive from the kind's interface, be constructible
// from `const demir::Params&` (the plugin's YAML block), and have a
// `static void validate_params(const demir::Params&)` that refuses, with demir::InputError at the
// key, every block the constructor would refuse, while building nothing: `demir validate` calls
// it, and the loader calls it before the constructor. A class whose constructor only reads its
// parameters may check them by constructing one: `{ (void)Gpr(params); }`.
#ifndef BOOST_DLL_USE_STD_FS
#define BOOST_DLL_USE_STD_FS
#endif
#include <boost/dll/alias.hpp>

#include <demir/config/params.hpp>
#include <demir/interfaces/cost_function.hpp>
#include <demir/interfaces/task_type.hpp>
#include <demir/interfaces/tie_break_rule.hpp>
#include <demir/interfaces/transport.hpp>
#include <demir/interfaces/world_model.hpp>
#include <demir/plugin/plugin.hpp>
#include <demir/version.hpp>

#include <type_traits>

// The generic mechanism under every kind's macro.
#define DEMIR_REGISTER_PLUGIN(Class, Interface, ID, VERSION, DESCRIPTION, EXAMPLE_YAML)               \
  static_assert(std::is_base_of_v<Interface, Class>,                                                 \
                "demir: " #Class " must derive publicly from " #Interface " to be registered as one"); \
  static_assert(std::is_constructible_v<Class, const ::demir::Params&>,                              \
                "demir: " #Class " needs a constructor taking (const demir::Params&)");              \
  static_assert(requires(const ::demir::Params& p) { Class::validate_params(p); },                   \
                "demir: " #Class " needs a static void validate_params(const demir::Params&) that "  \
                "refuses what its constructor refuses, building nothing (see docs/sdk.md)");          \
  namespace {                                                                                        \
  ::demir::Plugin* demir_plugin_create(const ::demir::Params& params) {                             \
    Interface* made = new Class(params);                                                             \
    return made;                                                                                     \
  }                                                                                                  \
  void demir_plugin_validate_params(const ::demir::Params& params) { Class::validate_params(params); } \
  const ::demir::plugin::Info demir_plugin_info_value{                                               \
      ::demir::plugin::kAbiVersion, sizeof(::demir::plugin::Info), Interface::kind, ID, VERSION,     \
      DESCRIPTION, EXAMPLE_YAML, DEMIR_VERSION_STRING, &demir_plugin_create,                         \
      &demir_plugin_validate_params};                                                                \
  const ::demir::plugin::Info* demir_plugin_info_get() { return &demir_plugin_info_value; }          \
  }                                                                                                  \
  BOOST_DLL_ALIAS(demir_plugin_info_get, demir_plugin_info)

#define DEMIR_REGISTER_TASK_TYPE(Class, ID, VERSION, DESCRIPTION, EXAMPLE_YAML) \
  DEMIR_REGISTER_PLUGIN(Class, ::demir::TaskType, ID, VERSION, DESCRIPTION, EXAMPLE_YAML)
#define DEMIR_REGISTER_COST_FUNCTION(Class, ID, VERSION, DESCRIPTION, EXAMPLE_YAML) \
  DEMIR_REGISTER_PLUGIN(Class, ::demir::CostFunction, ID, VERSION, DESCRIPTION, EXAMPLE_YAML)
#define DEMIR_REGISTER_TIE_BREAK_RULE(Class, ID, VERSION, DESCRIPTION, EXAMPLE_YAML) \
  DEMIR_REGISTER_PLUGIN(Class, ::demir::TieBreakRule, ID, VERSION, DESCRIPTION, EXAMPLE_YAML)
#define DEMIR_REGISTER_TRANSPORT(Class, ID, VERSION, DESCRIPTION, EXAMPLE_YAML) \
  DEMIR_REGISTER_PLUGIN(Class, ::demir::Transport, ID, VERSION, DESCRIPTION, EXAMPLE_YAML)
#define DEMIR_REGISTER_WORLD_MODEL(Class, ID, VERSION, DESCRIPTION, EXAMPLE_YAML) \
  DEMIR_REGISTER_PLUGIN(Class, ::demir::WorldModel, ID, VERSION, DESCRIPTION, EXAMPLE_YAML)
