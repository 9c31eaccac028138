// demir launch CONFIG [--bind EP] [--insecure] [--out DIR] [--overwrite] [--seed N] [--deterministic-summary] [--agent-timeout S]
//                     [--wait-agents S] [--realtime-factor F] [--trajectory-period S] [--quiet]
// A distributed run on this machine (docs/distributed.md): starts `demir world` (by default on a
// free tcp loopback port; --bind as for the world, --insecure likewise) and one `demir agent` process per robot (this same executable), leaves the
// usual files in DIR (agents' logs in DIR/agents/), and exits with the world's status. An agent
// that dies does not end the run; one that refuses its input, or this process being
// interrupted, stops every child.
#include "command.hpp"
#include "seed_flag.hpp"
#include "world_flags.hpp"

#include <demir/config/run_config.hpp>
#include <demir/core/error.hpp>
#include <demir/distributed/bind_exposure.hpp>
#include <demir/sim/output_folder.hpp>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <iostream>
#include <map>
#include <poll.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

namespace {

std::atomic<int> g_signal{0};
extern "C" void on_signal(int s) { g_signal = s; }

std::string self_exe() {
  std::error_code ec;
  auto p = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) throw std::runtime_error("cannot find this executable (/proc/self/exe): " + ec.message());
  return p.string();
}

// fork/exec `exe args`; stdout to `out_fd` (-1: inherited), stderr to `err_path` ("" inherited).
pid_t spawn(const std::string& exe, const std::vector<std::string>& args, int out_fd, const std::string& err_path) {
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error(std::string("fork failed: ") + std::strerror(errno));
  if (pid == 0) {
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);  // never outlive the launcher, even after kill -9
    if (out_fd >= 0) ::dup2(out_fd, STDOUT_FILENO);
    if (!err_path.empty()) {
      const int fd = ::open(err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      if (fd >= 0) ::dup2(fd, STDERR_FILENO);
    }
    std::vector<char*> argv{const_cast<char*>(exe.c_str())};
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ::execv(exe.c_str(), argv.data());
    std::fprintf(stderr, "demir launch: cannot start %s: %s\n", exe.c_str(), std::strerror(errno));
    ::_exit(127);
  }
  return pid;
}

int exit_code(int status) { return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status); }

class Children {
 public:
  ~Children() { stop(); }
  void add(pid_t pid, std::string name) { live_[pid] = std::move(name); }
  // One child that ended (pid, name, exit code), or nothing within `ms`.
  std::optional<std::tuple<pid_t, std::string, int>> reap(int ms) {
    const auto until = std::chrono::steady_clock::now() + std::chrono::milliseconds(ms);
    do {
      int st = 0;
      const pid_t p = ::waitpid(-1, &st, WNOHANG);
      if (p > 0 && live_.count(p)) {
        auto name = live_[p];
        live_.erase(p);
        return std::make_tuple(p, name, exit_code(st));
      }
      if (p <= 0) std::this_thread::sleep_for(std::chrono::milliseconds(5));
    } while (std::chrono::steady_clock::now() < until && !g_signal);
    return std::nullopt;
  }
  [[nodiscard]] bool empty() const { return live_.empty(); }
  // SIGTERM, then SIGKILL after a grace period, every child still running.
  void stop() {
    for (const auto& [pid, name] : live_) ::kill(pid, SIGTERM);
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(2);
    while (!live_.empty() && std::chrono::steady_clock::now() < until) {
      int st = 0;
      const pid_t p = ::waitpid(-1, &st, WNOHANG);
      if (p > 0) live_.erase(p);
      else std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    for (const auto& [pid, name] : live_) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, nullptr, 0);
    }
    live_.clear();
  }

 private:
  std::map<pid_t, std::string> live_;
};

// The world's first stdout line, "endpoint <EP>", within `seconds`; "" if it ended or stayed silent.
std::string read_endpoint(int fd, double seconds) {
  std::string line;
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < until && !g_signal) {
    pollfd p{fd, POLLIN, 0};
    if (::poll(&p, 1, 50) <= 0) continue;
    char c;
    if (::read(fd, &c, 1) != 1) return "";
    if (c == '\n') break;
    line += c;
  }
  const std::string prefix = "endpoint ";
  return line.rfind(prefix, 0) == 0 ? line.substr(prefix.size()) : "";
}

std::function<int()> setup(CLI::App& app) {
  auto* cmd = app.add_subcommand("launch", "Run a mission distributed over local processes: one world, one agent per robot");
  const auto f = demir::cli::add_world_flags(cmd);
  auto bind = std::make_shared<std::string>("tcp://127.0.0.1:0");
  cmd->add_option("--bind", *bind, "The world's control endpoint (default tcp://127.0.0.1:0: loopback, any free port)");

  return [=]() -> int {
    const auto cfg = demir::load_run_config(f->config);  // bad input: exit 2 before any process starts
    (void)demir::cli::seed_flag(f->seed);
    if (const auto refusal =
            demir::distributed::insecure_bind_refusal("demir launch", *bind, cfg.distributed.has("curve"), f->insecure);
        !refusal.empty())
      throw demir::InputError(refusal);
    const std::string exe = self_exe();
    const std::filesystem::path dir(f->out);
    demir::sim::claim_output_folder(dir, f->overwrite);  // the world then finds it marked as demir's
    std::filesystem::create_directories(dir / "agents");

    std::vector<std::string> world_args{"world", f->config, "--bind", *bind, "--out", f->out,
                                        "--wait-agents", std::to_string(f->wait), "--agent-timeout",
                                        std::to_string(f->timeout), "--realtime-factor", std::to_string(f->realtime),
                                        "--trajectory-period", std::to_string(f->traj)};
    if (!f->seed.empty()) world_args.insert(world_args.end(), {"--seed", f->seed});
    if (f->deterministic) world_args.push_back("--deterministic-summary");
    if (f->quiet) world_args.push_back("--quiet");
    if (f->insecure) world_args.push_back("--insecure");

    g_signal = 0;
    struct sigaction sa{};
    sa.sa_handler = on_signal;
    for (int s : {SIGINT, SIGTERM, SIGHUP}) ::sigaction(s, &sa, nullptr);

    int fds[2];
    if (::pipe(fds) != 0) throw std::runtime_error("pipe failed");
    Children children;
    const pid_t world = spawn(exe, world_args, fds[1], "");
    ::close(fds[1]);
    children.add(world, "world");
    const std::string endpoint = read_endpoint(fds[0], 30.0);
    if (endpoint.empty()) {
      ::close(fds[0]);
      if (auto r = children.reap(2000)) return std::get<2>(*r);  // the world refused the config: its status
      throw std::runtime_error("demir world did not report its endpoint");
    }
    // The rest of the world's stdout goes to ours.
    std::thread relay([fd = fds[0]] {
      char buf[4096];
      ssize_t n;
      while ((n = ::read(fd, buf, sizeof buf)) > 0) (void)!::write(STDOUT_FILENO, buf, static_cast<std::size_t>(n));
      ::close(fd);
    });
    relay.detach();

    for (const auto& r : cfg.team.robots) {
      const auto log = (dir / "agents" / (r.id + ".log")).string();
      children.add(spawn(exe, {"agent", f->config, "--robot", r.id, "--connect", endpoint, "--timeout",
                               std::to_string(f->wait + 30)}, -1, log),
                   "agent " + r.id);
    }
    while (true) {
      const auto ended = children.reap(200);
      if (g_signal) {
        std::cerr << "demir launch: interrupted (signal " << g_signal.load() << "); stopping the world and agents\n";
        children.stop();
        return 128 + g_signal.load();
      }
      if (!ended) continue;
      const auto& [pid, name, code] = *ended;
      if (pid == world) {
        // The world sent Shutdown; give agents a moment to leave, then make sure they have.
        const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(5);
        while (!children.empty() && std::chrono::steady_clock::now() < until) (void)children.reap(100);
        children.stop();
        return code;
      }
      // An agent that refused its input stops the run: every agent reads the same config. Any
      // other death (a crash, kill -9) is the world's to handle (docs/distributed.md, Failures):
      // the others presume the robot failed, the mission goes on, the summary names the agent.
      if (code == demir::cli::kBadInput) {
        std::cerr << "demir launch: " << name << " refused its input (log: " << (dir / "agents").string()
                  << "/); stopping the run\n";
        children.stop();
        return demir::cli::kBadInput;
      }
      if (code != 0)
        std::cerr << "demir launch: " << name << " ended with status " << code << " (log: " << (dir / "agents").string()
                  << "/); the world goes on without it\n";
    }
  };
}

}  // namespace

DEMIR_CLI_COMMAND("launch", setup);
