#include <demir/comms/ipc_endpoint.hpp>

#include <filesystem>

namespace demir::comms {

namespace {

// The file an ipc:// endpoint names; "" for other endpoints and Linux's abstract namespace (@).
std::string ipc_path(const std::string& endpoint) {
  const std::string scheme = "ipc://";
  if (endpoint.rfind(scheme, 0) != 0) return {};
  std::string path = endpoint.substr(scheme.size());
  return path.empty() || path[0] == '@' ? std::string() : path;
}

}  // namespace

void remove_ipc_socket(const std::string& endpoint) {
  const std::string path = ipc_path(endpoint);
  std::error_code ec;
  if (!path.empty() && std::filesystem::is_socket(std::filesystem::symlink_status(path, ec)))
    std::filesystem::remove(path, ec);
}

std::string ipc_bind_refusal(const std::string& endpoint) {
  const std::string path = ipc_path(endpoint);
  if (path.empty()) return {};
  std::error_code ec;
  const auto st = std::filesystem::symlink_status(path, ec);
  if (!std::filesystem::exists(st) && !std::filesystem::is_symlink(st)) return {};
  const char* what = std::filesystem::is_socket(st)      ? "a socket this run did not create (another run's, or a stale one)"
                     : std::filesystem::is_directory(st) ? "a folder"
                     : std::filesystem::is_symlink(st)   ? "a link"
                                                         : "a file";
  return "'" + endpoint + "': '" + path + "' exists and is " + what +
         "; binding would replace it. Name a path that does not exist (remove a stale socket yourself)";
}

}  // namespace demir::comms
