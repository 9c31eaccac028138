#pragma once
// Real hosts for the distributed tests: Linux network namespaces joined by veth pairs, made
// with iproute2 (`ip netns`, `ip link ... type veth`). A Lab is one "world" namespace and a
// number of "host" namespaces, each on its own point-to-point link 10.213.K.0/24 to the world
// (world side .1, host side .2). Everything it made is deleted when it goes, also when a test
// fails half-way. Needs root (CAP_SYS_ADMIN, CAP_NET_ADMIN) and `ip`: Lab::unavailable() says
// why not, for GTEST_SKIP.
#include <cstdlib>
#include <string>
#include <unistd.h>
#include <vector>

namespace demir::test {

class Lab {
 public:
  // Why no lab can be made here ("" = it can): no `ip`, or no privilege to make namespaces.
  static std::string unavailable() {
    if (std::system("ip -V >/dev/null 2>&1") != 0) return "iproute2's `ip` is not installed (apt-get install iproute2)";
    if (::geteuid() != 0) return "making network namespaces needs root (CAP_SYS_ADMIN and CAP_NET_ADMIN)";
    const std::string probe = "demirprobe" + std::to_string(::getpid());
    if (std::system(("ip netns add " + probe + " >/dev/null 2>&1").c_str()) != 0)
      return "`ip netns add` failed: no privilege to make network namespaces here (a container without CAP_SYS_ADMIN?)";
    const std::string veth = "dprobe" + std::to_string(::getpid() % 100000);
    const bool veth_ok =
        std::system(("ip -n " + probe + " link add " + veth + "a type veth peer name " + veth + "b >/dev/null 2>&1").c_str()) == 0;
    (void)std::system(("ip netns del " + probe + " >/dev/null 2>&1").c_str());  // and the pair in it
    if (!veth_ok) return "`ip link add ... type veth` failed: no veth support (kernel module veth) here";
    return "";
  }

  // A world namespace and `hosts` host namespaces, each linked to the world. ok() is false (and
  // error() says which command failed) when a step failed; whatever was made is still removed.
  explicit Lab(int hosts) : tag_(std::to_string(::getpid() % 100000)) {
    world_ = "demir" + tag_ + "w";
    if (!add_ns(world_)) return;
    for (int k = 1; k <= hosts; ++k) {
      const std::string ns = "demir" + tag_ + "h" + std::to_string(k);
      if (!add_ns(ns)) return;
      hosts_.push_back(ns);
      const std::string w = world_link(k), h = "h" + tag_ + "l" + std::to_string(k);
      const std::string net = "10.213." + std::to_string(k);
      if (!run("ip link add " + w + " type veth peer name " + h) || !run("ip link set " + w + " netns " + world_) ||
          !run("ip link set " + h + " netns " + ns) || !run("ip -n " + world_ + " addr add " + net + ".1/24 dev " + w) ||
          !run("ip -n " + ns + " addr add " + net + ".2/24 dev " + h) || !run("ip -n " + world_ + " link set " + w + " up") ||
          !run("ip -n " + ns + " link set " + h + " up"))
        return;
    }
    ok_ = true;
  }
  ~Lab() {
    // Deleting a namespace deletes the veth ends in it, and with them their peers.
    for (const auto& ns : made_) (void)std::system(("ip netns del " + ns + " >/dev/null 2>&1").c_str());
  }
  Lab(const Lab&) = delete;
  Lab& operator=(const Lab&) = delete;

  [[nodiscard]] bool ok() const { return ok_; }
  [[nodiscard]] const std::string& error() const { return error_; }
  [[nodiscard]] const std::string& world() const { return world_; }
  [[nodiscard]] const std::string& host(int k) const { return hosts_.at(static_cast<std::size_t>(k - 1)); }
  // The world's address as host `k` reaches it.
  [[nodiscard]] static std::string world_address(int k) { return "10.213." + std::to_string(k) + ".1"; }

  // Takes host k's link down (world side) or brings it back up.
  bool cut(int k) { return run("ip -n " + world_ + " link set " + world_link(k) + " down"); }
  bool heal(int k) { return run("ip -n " + world_ + " link set " + world_link(k) + " up"); }

 private:
  [[nodiscard]] std::string world_link(int k) const { return "w" + tag_ + "l" + std::to_string(k); }
  bool add_ns(const std::string& ns) {
    (void)std::system(("ip netns del " + ns + " >/dev/null 2>&1").c_str());  // left by a crashed run of this pid
    if (!run("ip netns add " + ns)) return false;
    made_.push_back(ns);
    return run("ip -n " + ns + " link set lo up");
  }
  bool run(const std::string& cmd) {
    if (std::system((cmd + " >/dev/null 2>&1").c_str()) == 0) return true;
    if (error_.empty()) error_ = "failed: " + cmd;
    return false;
  }

  std::string tag_;
  std::string world_;
  std::vector<std::string> hosts_;
  std::vector<std::string> made_;
  std::string error_;
  bool ok_{false};
};

}  // namespace demir::test
