#include <demir/distributed/run_report.hpp>

#include <nlohmann/json.hpp>

#include <fstream>

namespace demir::distributed {

void write_report(const std::filesystem::path& file, const std::string& endpoint, const std::vector<std::string>& robots,
                  const ControlStats& stats) {
  nlohmann::ordered_json j;
  j["endpoint"] = endpoint;
  j["robots"] = robots;
  auto dead = nlohmann::ordered_json::array();
  for (const auto& d : stats.dead) dead.push_back({{"robot", d.robot}, {"t", d.t}, {"reason", d.reason}});
  j["dead_agents"] = dead;
  j["malformed_frames"] = stats.malformed;
  j["refused_hellos"] = stats.refused_hellos;
  j["unbound_frames"] = stats.unbound;
  j["stale_replies"] = stats.stale;
  j["spoofed_messages"] = stats.spoofed;
  j["bad_payloads"] = stats.bad_payloads;
  j["curve"] = stats.curve;
  j["spoofed_hellos"] = stats.spoofed_hellos;
  j["curve_refused"] = stats.curve_refused;
  j["log_lines_suppressed"] = stats.log_lines_suppressed;
  j["largest_frame_received"] = stats.largest_frame_received;
  j["largest_frame_sent"] = stats.largest_frame_sent;
  std::ofstream(file) << j.dump(2) << '\n';
}

}  // namespace demir::distributed
