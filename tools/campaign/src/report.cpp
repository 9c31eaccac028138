#include <demir/campaign/report.hpp>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

namespace demir::campaign {

namespace {

std::string num(double x) {
  std::ostringstream ss;
  ss.precision(10);
  ss << x;
  return ss.str();
}

// RFC 4180: quoted when it holds a comma, a quote or a line break; quotes doubled.
std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string q = "\"";
  for (const char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

std::string verdict(const RunOutcome& o) {
  if (!o.ok()) return "violation";
  return o.achieved ? "achieved" : "unachievable";
}

struct Tally {
  std::size_t runs{0}, achievable{0}, achieved{0}, violating{0};
  std::map<std::string, std::size_t> violations;  // by name, runs that have it
  void add(const RunOutcome& o) {
    ++runs;
    achievable += o.oracle.achievable ? 1 : 0;
    achieved += o.achieved ? 1 : 0;
    violating += o.ok() ? 0 : 1;
    std::set<std::string> names;
    for (const auto& v : o.violations) names.insert(violation_name(v));
    for (const auto& n : names) ++violations[n];
  }
};

std::map<std::string, Tally> by_condition(const Campaign& c) {
  std::map<std::string, Tally> out;
  for (std::size_t i = 0; i < c.specs.size(); ++i) out[c.specs[i].condition()].add(c.outcomes[i]);
  return out;
}

}  // namespace

std::string violation_name(const std::string& v) { return v.substr(0, v.find(':')); }

void write_csv(const Campaign& c, const std::filesystem::path& file) {
  std::ofstream out(file);
  out << "run,condition,world,radio,range,loss,latency,jitter,duplicate,arena_x,arena_y,tasks,robots,places,deps,"
         "failures,seed,time_limit,achievable,achieved,reason,end_time,completion_time,tasks_achieved,messages,verdict,"
         "violations\n";
  for (std::size_t i = 0; i < c.specs.size(); ++i) {
    const auto& s = c.specs[i];
    const auto& o = c.outcomes[i];
    int places = 0, deps = 0;
    for (const auto& t : s.tasks) {
      for (const auto& sl : t.slots) places += sl.count;
      deps += static_cast<int>(t.deps.size());
    }
    std::string failures, violations;
    for (const auto& f : s.failures) failures += (failures.empty() ? "" : ";") + f.robot + "@" + num(f.at);
    for (const auto& v : o.violations) violations += (violations.empty() ? "" : " | ") + v;
    out << s.id << "," << s.condition() << "," << s.world << "," << s.radio.kind << "," << num(s.radio.range) << ","
        << num(s.radio.loss) << "," << num(s.radio.latency) << "," << num(s.radio.jitter) << ","
        << num(s.radio.duplicate) << "," << num(s.arena_x) << "," << num(s.arena_y) << "," << s.tasks.size() << ","
        << s.robots.size() << "," << places << "," << deps << "," << failures << "," << s.seed << ","
        << num(s.time_limit) << "," << (o.oracle.achievable ? 1 : 0) << "," << (o.achieved ? 1 : 0) << ","
        << csv_field(o.reason) << "," << num(o.end_time) << "," << num(o.completion_time) << "," << o.tasks_achieved
        << "," << o.messages << "," << verdict(o) << "," << csv_field(violations) << "\n";
  }
  if (!out) throw std::runtime_error("cannot write " + file.string());
}

nlohmann::ordered_json summary(const Campaign& c) {
  Tally all;
  double worst_ratio = 0;
  std::string worst_run;
  nlohmann::ordered_json failing = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < c.specs.size(); ++i) {
    const auto& o = c.outcomes[i];
    all.add(o);
    if (!o.ok()) failing.push_back(c.specs[i].id);
    if (o.achieved && c.specs[i].time_limit > 0 && o.completion_time / c.specs[i].time_limit > worst_ratio) {
      worst_ratio = o.completion_time / c.specs[i].time_limit;
      worst_run = c.specs[i].id;
    }
  }
  nlohmann::ordered_json j;
  j["campaign_seed"] = c.seed;
  j["runs"] = all.runs;
  j["jobs"] = c.jobs;
  j["elapsed_s"] = c.elapsed_s;
  j["achievable"] = all.achievable;
  j["achieved"] = all.achieved;
  j["runs_with_violations"] = all.violating;
  j["violations"] = all.violations;
  // How close the slowest achieved run came to its time bound (completion / bound).
  j["completion_over_bound_max"] = worst_ratio;
  j["completion_over_bound_max_run"] = worst_run;
  auto& conds = j["conditions"] = nlohmann::ordered_json::array();
  for (const auto& [name, t] : by_condition(c)) {
    nlohmann::ordered_json row;
    row["condition"] = name;
    row["runs"] = t.runs;
    row["achievable"] = t.achievable;
    row["achieved"] = t.achieved;
    row["runs_with_violations"] = t.violating;
    row["violations"] = t.violations;
    conds.push_back(row);
  }
  j["failing_runs"] = failing;
  return j;
}

std::string table(const Campaign& c) {
  std::string out;
  char line[160];
  std::snprintf(line, sizeof line, "%-26s %7s %11s %9s %11s\n", "condition", "runs", "achievable", "achieved", "violating");
  out += line;
  Tally all;
  for (const auto& [name, t] : by_condition(c)) {
    std::snprintf(line, sizeof line, "%-26s %7zu %11zu %9zu %11zu\n", name.c_str(), t.runs, t.achievable, t.achieved,
                  t.violating);
    out += line;
  }
  for (const auto& o : c.outcomes) all.add(o);
  std::snprintf(line, sizeof line, "%-26s %7zu %11zu %9zu %11zu\n", "all", all.runs, all.achievable, all.achieved,
                all.violating);
  out += line;
  for (const auto& [name, n] : all.violations) {
    std::snprintf(line, sizeof line, "  %-24s %7zu run(s)\n", name.c_str(), n);
    out += line;
  }
  return out;
}

}  // namespace demir::campaign
