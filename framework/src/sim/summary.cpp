#include "summary.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>

namespace demir::sim {

namespace {
double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const auto i = static_cast<std::size_t>(std::ceil(p * static_cast<double>(v.size())));
  return v[std::min(v.size() - 1, i == 0 ? 0 : i - 1)];
}
}  // namespace

std::string summary_json(const SummaryInput& in) {
  using Json = nlohmann::ordered_json;
  const auto& r = in.result;
  Json s;
  s["achieved"] = r.achieved;
  s["reason"] = r.reason;
  if (in.incomplete) s["incomplete"] = true;
  s["tasks_total"] = r.tasks_total;
  s["tasks_achieved"] = r.tasks_achieved;
  s["completion_time_s"] = r.completion_time;
  s["total_path_length_m"] = in.stats.total_path(in.ids);
  s["messages_sent"] = r.transport.sent;
  s["bytes_sent"] = r.transport.bytes_sent;
  s["messages_delivered"] = r.transport.delivered;
  s["messages_dropped"] = r.transport.dropped;
  s["messages_refused"] = r.refused;
  s["events_dropped"] = r.events_dropped;
  s["seed"] = in.seed;
  Json robots = Json::object();
  for (std::size_t i = 0; i < in.ids.size(); ++i) {
    const auto& id = in.ids[i];
    const auto& st = in.stats.robot(i);
    robots[id] = {{"busy_s", st.busy}, {"idle_s", st.idle}, {"path_length_m", st.path}, {"tasks", st.tasks},
                  {"failed", in.failures.failed(id)}};
    if (!in.lost[i].empty()) robots[id]["agent_lost"] = in.lost[i];
  }
  s["robots"] = robots;
  if (in.decision_us) {
    const auto& d = *in.decision_us;
    double sum = 0, mx = 0;
    for (double x : d) sum += x, mx = std::max(mx, x);
    s["decision_time_us"] = {{"count", d.size()},
                             {"mean", d.empty() ? 0.0 : sum / static_cast<double>(d.size())},
                             {"p50", percentile(d, 0.5)},
                             {"p99", percentile(d, 0.99)},
                             {"max", mx}};
  }
  return s.dump(2) + '\n';
}

}  // namespace demir::sim
