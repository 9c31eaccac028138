#pragma once
// Helpers for runner tests: load a run config, run it into a fresh folder, read what it wrote.
#include "support/checked_run.hpp"

#include <demir/config/run_config.hpp>
#include <demir/sim/runner.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>

namespace demir::test {

inline PluginLoader& sim_loader() {
  static PluginLoader loader = [] {
    auto path = PluginLoader::default_search_path();
    path.insert(path.begin(), DEMIR_SIM_PLUGIN_DIR);
    return PluginLoader(path);
  }();
  return loader;
}

inline RunConfig warmup() { return load_run_config(DEMIR_SOURCE_DIR "/configs/warmup.yaml"); }

// A config from YAML text; `mission` is written next to it.
inline RunConfig config_from(const std::string& name, const std::string& config_yaml, const std::string& mission_yaml) {
  const std::filesystem::path dir = std::filesystem::path(DEMIR_SIM_WORK_DIR) / "configs";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / (name + ".mission.yaml")) << mission_yaml;
  std::ofstream(dir / (name + ".yaml")) << "mission: " << name << ".mission.yaml\n" << config_yaml;
  return load_run_config((dir / (name + ".yaml")).string());
}

inline std::filesystem::path out_dir(const std::string& name) {
  const auto d = std::filesystem::path(DEMIR_SIM_WORK_DIR) / name;
  std::filesystem::remove_all(d);
  return d;
}

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Runs into a fresh folder and checks every invariant (support/checked_run.hpp).
inline sim::RunResult run_checked(const RunConfig& cfg, sim::RunOptions opt, const std::string& name,
                                  std::optional<double> duplicate_window = std::nullopt) {
  opt.deterministic_summary = true;
  return run_and_check(cfg, std::move(opt), sim_loader(), out_dir(name), duplicate_window);
}

inline std::vector<agent::Event> of_type(const sim::RunResult& r, const std::string& type, const std::string& task = "") {
  std::vector<agent::Event> out;
  for (const auto& e : r.events)
    if (e.type == type && (task.empty() || e.task == task)) out.push_back(e);
  return out;
}

inline bool has(const std::vector<std::string>& v, const std::string& s) {
  return std::find(v.begin(), v.end(), s) != v.end();
}

}  // namespace demir::test
