#include <demir/campaign/checked_run.hpp>

#include <demir/campaign/run_files.hpp>
#include <demir/check/invariants.hpp>
#include <demir/check/run_windows.hpp>
#include <demir/config/run_config.hpp>
#include <demir/sim/agent_setup.hpp>
#include <demir/sim/runner.hpp>

#include <chrono>
#include <fstream>

namespace demir::campaign {

RunOutcome checked_run(const RunSpec& spec, const std::filesystem::path& dir, PluginLoader& loader) {
  RunOutcome out;
  const auto t0 = std::chrono::steady_clock::now();
  try {
    std::filesystem::remove_all(dir);
    const auto config_path = write_run_files(spec, dir);
    // As `demir run` does: load and validate the files, then run with the config's failures.
    const RunConfig cfg = load_run_config(config_path.string());
    (void)validate_plugins(cfg, loader);
    sim::RunOptions opt;
    opt.out_dir = dir;
    opt.deterministic_summary = true;
    opt.trajectory_period = 1.0;
    for (const auto& f : cfg.failures) opt.failures.push_back({f.robot, f.at});
    const auto r = sim::run(cfg, opt, loader);
    out.achieved = r.achieved;
    out.reason = r.reason;
    out.end_time = r.end_time;
    out.completion_time = r.completion_time;
    out.tasks_total = r.tasks_total;
    out.tasks_achieved = r.tasks_achieved;
    out.messages = r.transport.sent;

    // The windows the run's own agent and radio settings allow, as every test's run is checked.
    const auto events = dir / "events.jsonl";
    for (const auto& v : check::check_invariants(events.string(), cfg.mission, cfg.team, check::run_windows(cfg, r.delivery_delay)))
      out.violations.push_back(v.invariant + ": events.jsonl:" + std::to_string(v.line) + ": " + v.message);

    std::map<std::string, std::vector<std::string>> type_caps;
    for (const auto& [id, type] : sim::load_task_plugins(cfg, loader).types) type_caps[id] = type->required_capabilities();
    std::ifstream in(events);
    out.oracle = achievability(in, cfg.mission, cfg.team, type_caps);
    for (auto& v : oracle_violations(out.oracle, {r.achieved, r.reason, r.end_time}, cfg.time_limit))
      out.violations.push_back(std::move(v));
  } catch (const std::exception& e) {
    out.violations.push_back(std::string("error: ") + e.what());
  }
  out.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace demir::campaign
