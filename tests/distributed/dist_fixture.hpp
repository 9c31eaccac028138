#pragma once
// Helpers for the distributed tests: fresh output folders, reading what a run wrote, and a
// `demir world` child bound to a free loopback port.
#include "child.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace demir::test {

namespace fs = std::filesystem;

inline const std::string kWarmup = DEMIR_SOURCE_DIR "/configs/warmup.yaml";

inline fs::path fresh(const std::string& name) {
  const auto d = fs::path(DEMIR_DIST_WORK_DIR) / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

inline std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

inline nlohmann::json json_of(const fs::path& p) { return nlohmann::json::parse(slurp(p)); }

inline std::vector<nlohmann::json> events_of(const fs::path& p) {
  std::vector<nlohmann::json> v;
  std::istringstream in(slurp(p));
  for (std::string line; std::getline(in, line);) v.push_back(nlohmann::json::parse(line));
  return v;
}

// `demir ARGS` through the shell; its exit status.
inline int demir_cli(const std::string& args) {
  const int st = std::system((std::string(DEMIR_CLI) + " " + args).c_str());
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

// Whether the world's log at `log` names every robot of `robots` as joined within `seconds`:
// what a test waits for before it acts on a running team (a fixed pause loses that race on a
// slow, sanitized build).
inline bool wait_joined(const fs::path& log, const std::vector<std::string>& robots, double seconds = 30) {
  const auto all_joined = [&] {
    const std::string text = slurp(log);
    return std::all_of(robots.begin(), robots.end(), [&](const std::string& r) {
      return text.find("demir world: robot " + r + " joined\n") != std::string::npos;
    });
  };
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (!all_joined()) {
    if (std::chrono::steady_clock::now() > until) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return true;
}

// A `demir world` on a free loopback port; its endpoint read from its stdout. Logs in out/.
// Not --quiet unless asked: wait_joined reads its "robot X joined" lines.
struct World {
  fs::path out;
  std::unique_ptr<Child> child;
  std::string endpoint;
  World(const std::string& name, const std::string& config, const std::vector<std::string>& extra = {})
      : out(fresh(name)) {
    std::vector<std::string> args{"world", config, "--bind", "tcp://127.0.0.1:0", "--out", out.string(),
                                  "--deterministic-summary"};
    if (std::find(extra.begin(), extra.end(), "--wait-agents") == extra.end()) args.insert(args.end(), {"--wait-agents", "20"});
    args.insert(args.end(), extra.begin(), extra.end());
    child = std::make_unique<Child>(args, (out / "world.log").string());
    const std::string line = child->read_line();
    if (line.rfind("endpoint ", 0) == 0) endpoint = line.substr(9);
  }
  [[nodiscard]] bool wait_joined(const std::vector<std::string>& robots, double seconds = 30) const {
    return demir::test::wait_joined(out / "world.log", robots, seconds);
  }
  std::unique_ptr<Child> agent(const std::string& robot, const std::string& config = kWarmup) const {
    return std::make_unique<Child>(
        std::vector<std::string>{"agent", config, "--robot", robot, "--connect", endpoint, "--timeout", "30"},
        (out / ("agent-" + robot + ".log")).string());
  }
};

}  // namespace demir::test
