#pragma once
// Child processes for the distributed tests: the real `demir` executable, started with
// fork/exec, its stdout readable (for the world's "endpoint" line), killable by pid; optionally
// inside a network namespace (netns.hpp).
#include <chrono>
#include <csignal>
#include <cstdio>
#include <fcntl.h>
#include <optional>
#include <sched.h>
#include <string>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>
#include <vector>

namespace demir::test {

class Child {
 public:
  // Starts DEMIR_CLI with `args`; stdout goes to a pipe (read_line), stderr to `log` (appended).
  // With `netns`, in the network namespace of that name (/run/netns/NAME, as `ip netns` makes).
  Child(const std::vector<std::string>& args, const std::string& log, const std::string& netns = "") {
    int fds[2];
    if (::pipe(fds) != 0) return;
    pid_ = ::fork();
    if (pid_ == 0) {
      ::dup2(fds[1], STDOUT_FILENO);
      ::close(fds[0]);
      ::close(fds[1]);
      if (std::FILE* f = std::fopen(log.c_str(), "a")) ::dup2(::fileno(f), STDERR_FILENO);
      if (!netns.empty()) {
        const int ns = ::open(("/run/netns/" + netns).c_str(), O_RDONLY | O_CLOEXEC);
        if (ns < 0 || ::setns(ns, CLONE_NEWNET) != 0) {
          std::perror(("setns " + netns).c_str());
          ::_exit(126);
        }
        ::close(ns);
      }
      std::vector<char*> argv;
      static std::string exe = DEMIR_CLI;
      argv.push_back(exe.data());
      for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
      argv.push_back(nullptr);
      ::execv(exe.c_str(), argv.data());
      ::_exit(127);
    }
    ::close(fds[1]);
    out_ = fds[0];
  }
  ~Child() {
    if (pid_ > 0 && !status_) {
      ::kill(pid_, SIGKILL);
      wait();
    }
    if (out_ >= 0) ::close(out_);
  }
  Child(const Child&) = delete;
  Child& operator=(const Child&) = delete;

  [[nodiscard]] pid_t pid() const { return pid_; }

  // One line of its stdout (blocking; "" at end of file).
  std::string read_line() {
    std::string line;
    char c;
    while (::read(out_, &c, 1) == 1 && c != '\n') line += c;
    return line;
  }

  // Its exit status (-1 when killed by a signal), waiting at most `seconds`; nullopt = still running.
  std::optional<int> wait(double seconds = 60) {
    const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    while (!status_) {
      int st = 0;
      const pid_t r = ::waitpid(pid_, &st, WNOHANG);
      if (r == pid_) status_ = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
      else if (std::chrono::steady_clock::now() > until) return std::nullopt;
      else std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return status_;
  }

 private:
  pid_t pid_{-1};
  int out_{-1};
  std::optional<int> status_;
};

}  // namespace demir::test
