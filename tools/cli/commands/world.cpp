// demir world CONFIG [--bind EP] [--insecure] [--out DIR] [--seed N] [--deterministic-summary] [--wait-agents S]
//                    [--agent-timeout S] [--realtime-factor F] [--trajectory-period S] [--quiet]
// The world process of a distributed run (docs/distributed.md): hosts the world model, the
// transport and the clock, and drives one `demir agent` process per robot in lockstep. Prints
// "endpoint <EP>" on stdout once bound. Without CURVE, an endpoint other hosts can reach needs
// --insecure. Exit status as `demir run`: 0 achieved, 3 not, 2 bad input.
#include "command.hpp"
#include "run_progress.hpp"
#include "seed_flag.hpp"
#include "world_flags.hpp"

#include <demir/config/run_config.hpp>
#include <demir/distributed/bind_exposure.hpp>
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
  const auto f = demir::cli::add_world_flags(cmd);
  auto bind = std::make_shared<std::string>("tcp://*:5555");
  cmd->add_option("--bind", *bind, "Control endpoint agents connect to (default tcp://*:5555; port 0 = any free)");

  return [=]() -> int {
    auto cfg = demir::load_run_config(f->config);
    if (const auto seed = demir::cli::seed_flag(f->seed)) cfg.seed = *seed;
    if (!(f->wait > 0)) throw demir::InputError("--wait-agents must be > 0 seconds");
    if (!(f->timeout > 0)) throw demir::InputError("--agent-timeout must be > 0 seconds");
    if (!(f->realtime >= 0)) throw demir::InputError("--realtime-factor must be >= 0");
    if (!(f->traj >= 0)) throw demir::InputError("--trajectory-period must be >= 0");
    demir::PluginLoader loader;
    (void)demir::validate_plugins(cfg, loader);

    demir::distributed::WorldServerOptions so;
    so.bind = *bind;
    for (const auto& r : cfg.team.robots) so.robots.push_back(r.id);
    so.config_key = demir::distributed::config_digest(cfg);
    so.request_timeout = f->timeout;
    so.realtime_factor = f->realtime;
    so.quiet = f->quiet;
    so.curve = demir::distributed::read_world_curve(cfg.distributed, so.robots);  // CURVE when configured
    if (const auto refusal = demir::distributed::insecure_bind_refusal("demir world", so.bind, so.curve.has_value(), f->insecure);
        !refusal.empty())
      throw demir::InputError(refusal);
    demir::distributed::WorldServer server(so);
    std::cout << "endpoint " << server.endpoint() << std::endl;  // flushed: `demir launch` reads it
    if (!f->quiet) std::cerr << "demir world: waiting for " << so.robots.size() << " agents at " << server.endpoint() << "\n";
    server.wait_for_agents(f->wait);

    demir::sim::RunOptions opt;
    opt.out_dir = f->out;
    opt.overwrite = f->overwrite;
    opt.deterministic_summary = f->deterministic;
    opt.progress = demir::cli::run_progress(f->quiet);
    opt.trajectory_period = f->traj;
    opt.agents = demir::distributed::remote_agents(server);
    // The config's `failures:` happen to the robots' bodies, which the world owns (as in demir run).
    for (const auto& fail : cfg.failures) opt.failures.push_back({fail.robot, fail.at});
    demir::sim::RunResult r;
    try {
      r = demir::sim::run(cfg, opt, loader);
    } catch (...) {
      server.shutdown("the world failed");
      throw;
    }
    server.shutdown(r.reason);
    demir::distributed::write_report(std::filesystem::path(f->out) / "distributed.json", server.endpoint(), so.robots,
                                     server.stats());
    const auto& st = server.stats();
    if (!f->quiet)
      std::cerr << (r.achieved ? "achieved" : "not achieved") << " (" << r.reason << ") at t = " << r.end_time << " s, "
                << r.tasks_achieved << "/" << r.tasks_total << " tasks, " << r.transport.sent << " messages, "
                << st.dead.size() << " dead agents, " << st.malformed + st.unbound + st.stale << " control frames dropped -> "
                << f->out << "\n";
    return r.achieved ? demir::cli::kOk : demir::cli::kNotAchieved;
  };
}

}  // namespace

DEMIR_CLI_COMMAND("world", setup);
