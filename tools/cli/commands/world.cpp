// demir world CONFIG [--bind EP] [--out DIR] [--seed N] [--deterministic-summary] [--wait-agents S]
//                    [--agent-timeout S] [--realtime-factor F] [--trajectory-period S] [--quiet]
// The world process of a distributed run (docs/distributed.md): hosts the world model, the
// transport and the clock, and drives one `demir agent` process per robot in lockstep. Prints
// "endpoint <EP>" on stdout once bound. Exit status as `demir run`: 0 achieved, 3 not, 2 bad input.
#include "command.hpp"

#include <demir/config/run_config.hpp>
#include <demir/distributed/config_hash.hpp>
#include <demir/distributed/remote_agent.hpp>
#include <demir/distributed/run_report.hpp>
#include <demir/distributed/world_server.hpp>
#include <demir/plugin/loader.hpp>
#include <demir/sim/runner.hpp>

#include <cstdio>
#include <iostream>

namespace {

std::function<int()> setup(CLI::App& app) {
  auto* cmd = app.add_subcommand("world", "Host the world of a distributed run; agents join with `demir agent`");
  auto config = std::make_shared<std::string>();
  auto bind = std::make_shared<std::string>("tcp://*:5555");
  auto out = std::make_shared<std::string>("out");
  auto seed = std::make_shared<long long>(-1);
  auto quiet = std::make_shared<bool>(false);
  auto deterministic = std::make_shared<bool>(false);
  auto wait = std::make_shared<double>(30.0);
  auto timeout = std::make_shared<double>(5.0);
  auto realtime = std::make_shared<double>(0.0);
  auto traj = std::make_shared<double>(0.5);
  cmd->add_option("CONFIG", *config, "Run config (YAML)")->required();
  cmd->add_option("--bind", *bind, "Control endpoint agents connect to (default tcp://*:5555; port 0 = any free)");
  cmd->add_option("--out", *out, "Output folder (default: out)");
  cmd->add_option("--seed", *seed, "Seed, overriding the config's");
  cmd->add_flag("-q,--quiet", *quiet, "No progress line on stderr");
  cmd->add_flag("--deterministic-summary", *deterministic, "Leave wall-clock decision timings out of summary.json");
  cmd->add_option("--wait-agents", *wait, "Seconds to wait for every robot's agent to join (default 30)");
  cmd->add_option("--agent-timeout", *timeout, "Seconds an agent has to answer a request before it is dead (default 5)");
  cmd->add_option("--realtime-factor", *realtime, "Run simulated time at most this many times wall time (0: as fast as possible)");
  cmd->add_option("--trajectory-period", *traj, "Seconds between trajectory rows (0: every step)");

  return [=]() -> int {
    auto cfg = demir::load_run_config(*config);
    if (*seed >= 0) cfg.seed = static_cast<std::uint64_t>(*seed);
    if (!(*wait > 0)) throw demir::InputError("--wait-agents must be > 0 seconds");
    if (!(*timeout > 0)) throw demir::InputError("--agent-timeout must be > 0 seconds");
    if (!(*realtime >= 0)) throw demir::InputError("--realtime-factor must be >= 0");
    if (!(*traj >= 0)) throw demir::InputError("--trajectory-period must be >= 0");
    demir::PluginLoader loader;
    (void)demir::validate_plugins(cfg, loader);

    demir::distributed::WorldServerOptions so;
    so.bind = *bind;
    for (const auto& r : cfg.team.robots) so.robots.push_back(r.id);
    so.config_hash = demir::distributed::config_hash(cfg);
    so.request_timeout = *timeout;
    so.realtime_factor = *realtime;
    so.curve = demir::distributed::read_world_curve(cfg.distributed, so.robots);  // CURVE when configured
    demir::distributed::WorldServer server(so);
    std::cout << "endpoint " << server.endpoint() << std::endl;  // flushed: `demir launch` reads it
    if (!*quiet) std::cerr << "demir world: waiting for " << so.robots.size() << " agents at " << server.endpoint() << "\n";
    server.wait_for_agents(*wait);

    demir::sim::RunOptions opt;
    opt.out_dir = *out;
    opt.deterministic_summary = *deterministic;
    opt.progress = !*quiet;
    opt.trajectory_period = *traj;
    opt.agents = demir::distributed::remote_agents(server);
    // The config's `failures:` happen to the robots' bodies, which the world owns (as in demir run).
    for (const auto& f : cfg.failures) opt.failures.push_back({f.robot, f.at});
    demir::sim::RunResult r;
    try {
      r = demir::sim::run(cfg, opt, loader);
    } catch (...) {
      server.shutdown("the world failed");
      throw;
    }
    server.shutdown(r.reason);
    demir::distributed::write_report(std::filesystem::path(*out) / "distributed.json", server.endpoint(), so.robots,
                                     server.stats());
    const auto& st = server.stats();
    if (!*quiet)
      std::cerr << (r.achieved ? "achieved" : "not achieved") << " (" << r.reason << ") at t = " << r.end_time << " s, "
                << r.tasks_achieved << "/" << r.tasks_total << " tasks, " << r.transport.sent << " messages, "
                << st.dead.size() << " dead agents, " << st.malformed + st.unbound + st.stale << " control frames dropped -> "
                << *out << "\n";
    return r.achieved ? demir::cli::kOk : demir::cli::kNotAchieved;
  };
}

}  // namespace

DEMIR_CLI_COMMAND("world", setup);
