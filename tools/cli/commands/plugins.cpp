// demir plugins [--kind K] [--json] | demir plugins describe ID
#include "command.hpp"

#include <demir/plugin/loader.hpp>

#include <nlohmann/json.hpp>

#include <iomanip>
#include <iostream>

namespace {

std::function<int()> setup(CLI::App& app) {
  auto* cmd = app.add_subcommand("plugins", "List the plugins found on the search path, or describe one");
  auto kind = std::make_shared<std::string>();
  auto json = std::make_shared<bool>(false);
  auto verbose = std::make_shared<bool>(false);
  cmd->add_option("--kind", *kind, "Only this kind (task_type, cost_function, tie_break_rule, transport, world_model)");
  cmd->add_flag("--json", *json, "Machine-readable output");
  cmd->add_flag("-v,--verbose", *verbose, "Also list the search path and refused files");
  auto* describe = cmd->add_subcommand("describe", "Print a plugin's manifest and example YAML block");
  auto id = std::make_shared<std::string>();
  describe->add_option("ID", *id, "Plugin id, e.g. gpr")->required();

  return [=]() -> int {
    demir::PluginLoader loader;
    if (describe->parsed()) {
      demir::PluginRecord rec;
      demir::plugin::Kind k{};
      if (!kind->empty()) {
        if (!demir::plugin::parse_kind(*kind, k)) throw demir::InputError("unknown plugin kind '" + *kind + "'");
        rec = loader.find(k, *id);
      } else {
        rec = loader.find(*id);
      }
      std::cout << "id:          " << rec.id << "\n"
                << "kind:        " << demir::plugin::to_string(rec.kind) << "\n"
                << "version:     " << rec.version << "\n"
                << "file:        " << rec.file.string() << "\n"
                << "description: " << rec.description << "\n\n"
                << "# example configuration\n"
                << rec.example_yaml << (rec.example_yaml.ends_with('\n') ? "" : "\n");
      return demir::cli::kOk;
    }
    demir::plugin::Kind filter{};
    if (!kind->empty() && !demir::plugin::parse_kind(*kind, filter))
      throw demir::InputError("unknown plugin kind '" + *kind + "'");
    const auto& all = loader.plugins();
    if (*json) {
      nlohmann::json out = nlohmann::json::array();
      for (const auto& r : all) {
        if (!kind->empty() && r.kind != filter) continue;
        out.push_back({{"id", r.id}, {"kind", demir::plugin::to_string(r.kind)}, {"version", r.version},
                       {"file", r.file.string()}, {"description", r.description}});
      }
      std::cout << out.dump(2) << "\n";
      return demir::cli::kOk;
    }
    // Columns as wide as their longest entry (and a space), whatever an id's length.
    std::vector<const demir::PluginRecord*> shown;
    std::size_t id_w = 2, kind_w = 4, version_w = 7;
    for (const auto& r : all) {
      if (!kind->empty() && r.kind != filter) continue;
      shown.push_back(&r);
      id_w = std::max(id_w, r.id.size());
      kind_w = std::max(kind_w, std::string(demir::plugin::to_string(r.kind)).size());
      version_w = std::max(version_w, r.version.size());
    }
    const auto w = [](std::size_t n) { return static_cast<int>(n + 2); };
    std::cout << std::left << std::setw(w(id_w)) << "ID" << std::setw(w(kind_w)) << "KIND" << std::setw(w(version_w))
              << "VERSION" << "DESCRIPTION\n";
    for (const auto* r : shown)
      std::cout << std::left << std::setw(w(id_w)) << r->id << std::setw(w(kind_w)) << demir::plugin::to_string(r->kind)
                << std::setw(w(version_w)) << r->version << r->description << "\n"
                << std::setw(w(id_w) + w(kind_w) + w(version_w)) << "" << r->file.string() << "\n";
    if (*verbose) {
      std::cout << "\nsearch path:\n";
      for (const auto& p : loader.search_path()) std::cout << "  " << p.string() << "\n";
    }
    for (const auto& r : loader.rejected()) std::cerr << "refused " << r.file.string() << ": " << r.reason << "\n";
    return demir::cli::kOk;
  };
}

}  // namespace

DEMIR_CLI_COMMAND("plugins", setup);
