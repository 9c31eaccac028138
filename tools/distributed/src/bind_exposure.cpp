#include <demir/distributed/bind_exposure.hpp>

#include <arpa/inet.h>

namespace demir::distributed {

namespace {

bool loopback_host(std::string host) {
  if (host.size() >= 2 && host.front() == '[' && host.back() == ']') host = host.substr(1, host.size() - 2);
  if (host == "localhost" || host == "lo" || host == "::1") return true;
  in_addr v4{};
  if (::inet_pton(AF_INET, host.c_str(), &v4) == 1) return (ntohl(v4.s_addr) >> 24) == 127;
  in6_addr v6{};
  if (::inet_pton(AF_INET6, host.c_str(), &v6) == 1) return IN6_IS_ADDR_LOOPBACK(&v6);
  return false;
}

}  // namespace

std::string remote_exposure(const std::string& endpoint) {
  if (endpoint.rfind("ipc://", 0) == 0 || endpoint.rfind("inproc://", 0) == 0) return "";
  if (endpoint.rfind("tcp://", 0) != 0) return "only ipc://, inproc:// and loopback tcp:// stay on this host";
  const std::string rest = endpoint.substr(6);
  const auto colon = rest.rfind(':');
  const std::string host = colon == std::string::npos ? rest : rest.substr(0, colon);
  if (loopback_host(host)) return "";
  if (host == "*") return "tcp://* listens on every interface";
  return "'" + host + "' is not a loopback address";
}

std::string insecure_bind_refusal(const std::string& command, const std::string& endpoint, bool curve, bool insecure) {
  if (curve || insecure) return "";
  const std::string why = remote_exposure(endpoint);
  if (why.empty()) return "";
  return command + ": binding " + endpoint + " without CURVE: anyone who reaches it sees the run in the clear, and anyone holding the config files can join it (" + why +
         "); configure distributed.curve, bind a loopback or ipc:// endpoint, or pass --insecure";
}

}  // namespace demir::distributed
