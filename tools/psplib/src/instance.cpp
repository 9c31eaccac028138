// The `.sm` reader. The format is fixed-layout text in sections separated by lines of '*'; this
// reader finds sections by their titles and reads rows as whitespace-separated integers, so
// spacing may vary, but counts, numbering and ranges are checked strictly.
#include <demir/psplib/instance.hpp>

#include <demir/core/input_file.hpp>

#include <charconv>
#include <filesystem>
#include <sstream>
#include <limits>
#include <map>
#include <optional>

namespace demir::psplib {

namespace {

struct Token {
  std::string text;
  int column{0};  // 1-based
};

struct Line {
  int number{0};
  std::string text;
  std::vector<Token> tokens;
};

std::vector<Token> split(const std::string& s) {
  std::vector<Token> out;
  std::size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i]))) ++i;
    if (i >= s.size()) break;
    const std::size_t j = i;
    while (i < s.size() && !std::isspace(static_cast<unsigned char>(s[i]))) ++i;
    out.push_back({s.substr(j, i - j), static_cast<int>(j) + 1});
  }
  return out;
}

std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t\r");
  if (a == std::string::npos) return "";
  return s.substr(a, s.find_last_not_of(" \t\r") - a + 1);
}

// Values larger than this are not PSPLIB data but corruption; refusing them keeps sums exact.
constexpr int kMaxValue = 1'000'000;

class Reader {
 public:
  Reader(std::istream& in, std::string file) : file_(std::move(file)) {
    std::string text;
    int n = 0;
    while (std::getline(in, text)) {
      if (!text.empty() && text.back() == '\r') text.pop_back();
      lines_.push_back({++n, text, split(text)});
    }
  }

  Instance read() {
    Instance inst;
    inst.file = file_;
    inst.name = std::filesystem::path(file_).stem().string();
    if (lines_.empty()) fail(0, 0, "empty file: expected a PSPLIB single-mode (.sm) instance");

    const Line& projects = keyed("projects");
    if (const int p = value(projects); p != 1)
      fail(projects, "only single-project instances are supported, found " + std::to_string(p) + " projects");
    const Line& jobs_line = keyed("jobs (incl. supersource/sink )");
    const int n = value(jobs_line);
    if (n < 2) fail(jobs_line, "expected at least 2 jobs (the dummy source and sink), found " + std::to_string(n));
    inst.horizon = value(keyed("horizon"));
    const Line& renewable = keyed("- renewable");
    const int k = value(renewable);
    if (k < 1) fail(renewable, "expected at least one renewable resource, found " + std::to_string(k));
    for (const char* other : {"- nonrenewable", "- doubly constrained"}) {
      const Line& l = keyed(other);
      if (value(l) != 0)
        fail(l, std::string(other + 2) + " resources are not supported (demir robots are renewable resources)");
    }

    inst.jobs.resize(static_cast<std::size_t>(n));
    for (int j = 0; j < n; ++j) inst.jobs[static_cast<std::size_t>(j)].number = j + 1;
    read_precedence(inst, n);
    read_requests(inst, n, k);
    read_capacities(inst, k);
    check_requests(inst);
    check_acyclic(inst);
    return inst;
  }

 private:
  [[noreturn]] void fail(int line, int column, const std::string& message) const {
    throw InputError(SourceLocation{file_, line, column}, message);
  }
  [[noreturn]] void fail(const Line& l, const std::string& message) const { fail(l.number, 1, message); }
  [[noreturn]] void fail(const Line& l, const Token& t, const std::string& message) const {
    fail(l.number, t.column, message);
  }

  int integer(const Line& l, const Token& t, const char* what) const {
    int v = 0;
    const auto* end = t.text.data() + t.text.size();
    const auto [ptr, ec] = std::from_chars(t.text.data(), end, v);
    if (ec != std::errc() || ptr != end) fail(l, t, std::string("expected an integer (") + what + "), found '" + t.text + "'");
    if (v < 0 || v > kMaxValue)
      fail(l, t, std::string(what) + " must be in 0.." + std::to_string(kMaxValue) + ", found " + t.text);
    return v;
  }

  // The line `key : value ...`; its first value token is read by value().
  const Line& keyed(const std::string& key) {
    for (const auto& l : lines_) {
      const auto colon = l.text.find(':');
      if (colon != std::string::npos && trim(l.text.substr(0, colon)) == key) return l;
    }
    fail(0, 0, "missing line '" + key + " : ...'; is this a PSPLIB single-mode (.sm) file?");
  }
  int value(const Line& l) const {
    const auto colon = l.text.find(':');
    for (const auto& t : l.tokens)
      if (t.column > static_cast<int>(colon) + 1) return integer(l, t, "a count");
    fail(l.number, static_cast<int>(colon) + 2, "expected a number after ':'");
  }

  // Rows of integers under a section title, up to the next line of '*'. Text lines (headers,
  // dashes) may only come before the first row.
  std::vector<const Line*> section(const std::string& title, const Line** title_line = nullptr) const {
    std::size_t i = 0;
    while (i < lines_.size() && trim(lines_[i].text) != title) ++i;
    if (i == lines_.size()) fail(0, 0, "missing section '" + title + "'");
    if (title_line) *title_line = &lines_[i];
    std::vector<const Line*> rows;
    for (++i; i < lines_.size() && !trim(lines_[i].text).starts_with('*'); ++i) {
      const Line& l = lines_[i];
      if (l.tokens.empty()) continue;
      const char c = l.tokens[0].text[0];
      const bool numeric = (c >= '0' && c <= '9') || c == '-' || c == '+';
      if (numeric && !l.tokens[0].text.starts_with("--")) {
        rows.push_back(&l);
      } else if (!rows.empty()) {
        fail(l, l.tokens[0], "expected a row of integers in section '" + title + "', found '" + l.tokens[0].text + "'");
      }
    }
    return rows;
  }

  void expect_rows(const std::vector<const Line*>& rows, const Line* title, std::size_t n, const char* what) const {
    if (rows.size() == n) return;
    const Line& at = rows.size() > n ? *rows[n] : rows.empty() ? *title : *rows.back();
    fail(at, std::string(what) + ": expected " + std::to_string(n) + " rows, one per job, found " + std::to_string(rows.size()));
  }

  void read_precedence(Instance& inst, int n) const {
    const Line* title = nullptr;
    const auto rows = section("PRECEDENCE RELATIONS:", &title);
    expect_rows(rows, title, static_cast<std::size_t>(n), "PRECEDENCE RELATIONS");
    for (int j = 0; j < n; ++j) {
      const Line& l = *rows[static_cast<std::size_t>(j)];
      if (l.tokens.size() < 3) fail(l, "expected 'jobnr. #modes #successors successors...'");
      check_number(l, j + 1);
      if (integer(l, l.tokens[1], "#modes") != 1)
        fail(l, l.tokens[1], "only single-mode instances are supported, found " + l.tokens[1].text + " modes");
      const int count = integer(l, l.tokens[2], "#successors");
      if (static_cast<std::size_t>(count) != l.tokens.size() - 3)
        fail(l, l.tokens[2], "job " + std::to_string(j + 1) + " declares " + std::to_string(count) + " successors but lists " +
                                 std::to_string(l.tokens.size() - 3));
      inst.jobs[static_cast<std::size_t>(j)].precedence_line = l.number;
      auto& succ = inst.jobs[static_cast<std::size_t>(j)].successors;
      for (std::size_t s = 3; s < l.tokens.size(); ++s) {
        const int v = integer(l, l.tokens[s], "a successor job number");
        if (v < 1 || v > n) fail(l, l.tokens[s], "successor " + l.tokens[s].text + " is not a job (1.." + std::to_string(n) + ")");
        if (v == j + 1) fail(l, l.tokens[s], "job " + std::to_string(v) + " is its own successor");
        succ.push_back(v);
      }
    }
  }

  void read_requests(Instance& inst, int n, int k) const {
    const Line* title = nullptr;
    const auto rows = section("REQUESTS/DURATIONS:", &title);
    expect_rows(rows, title, static_cast<std::size_t>(n), "REQUESTS/DURATIONS");
    for (int j = 0; j < n; ++j) {
      const Line& l = *rows[static_cast<std::size_t>(j)];
      if (l.tokens.size() != static_cast<std::size_t>(3 + k))
        fail(l, "expected 'jobnr. mode duration' and " + std::to_string(k) + " requests, found " +
                    std::to_string(l.tokens.size()) + " numbers");
      check_number(l, j + 1);
      if (integer(l, l.tokens[1], "mode") != 1) fail(l, l.tokens[1], "only mode 1 is supported, found " + l.tokens[1].text);
      auto& job = inst.jobs[static_cast<std::size_t>(j)];
      job.line = l.number;
      job.duration = integer(l, l.tokens[2], "a duration");
      for (int r = 0; r < k; ++r) job.requests.push_back(integer(l, l.tokens[static_cast<std::size_t>(3 + r)], "a request"));
    }
  }

  void read_capacities(Instance& inst, int k) {
    const Line* title = nullptr;
    const auto rows = section("RESOURCEAVAILABILITIES:", &title);
    if (rows.size() != 1) fail(rows.empty() ? *title : *rows[1], "RESOURCEAVAILABILITIES: expected one row of capacities");
    const Line& l = *rows[0];
    if (l.tokens.size() != static_cast<std::size_t>(k))
      fail(l, "expected " + std::to_string(k) + " capacities, found " + std::to_string(l.tokens.size()));
    for (const auto& t : l.tokens) inst.capacities.push_back(integer(l, t, "a capacity"));
    capacity_line_ = inst.capacities_line = l.number;
  }

  void check_number(const Line& l, int expected) const {
    if (integer(l, l.tokens[0], "a job number") != expected)
      fail(l, l.tokens[0], "expected job " + std::to_string(expected) + ", found " + l.tokens[0].text);
  }

  void check_requests(const Instance& inst) const {
    for (const auto& job : inst.jobs)
      for (std::size_t r = 0; r < job.requests.size(); ++r)
        if (job.requests[r] > inst.capacities[r])
          fail(job.line, 1, "job " + std::to_string(job.number) + " requests " + std::to_string(job.requests[r]) +
                                " units of R" + std::to_string(r + 1) + " but its capacity is " +
                                std::to_string(inst.capacities[r]) + " (line " + std::to_string(capacity_line_) +
                                "): the instance is infeasible");
  }

  // Kahn's algorithm; a cycle is reported at the row of one job on it.
  void check_acyclic(const Instance& inst) const {
    const std::size_t n = inst.jobs.size();
    std::vector<int> indegree(n, 0);
    for (const auto& j : inst.jobs)
      for (const int s : j.successors) ++indegree[static_cast<std::size_t>(s - 1)];
    std::vector<int> ready;
    for (std::size_t i = 0; i < n; ++i)
      if (indegree[i] == 0) ready.push_back(static_cast<int>(i));
    std::size_t done = 0;
    while (!ready.empty()) {
      const int i = ready.back();
      ready.pop_back();
      ++done;
      for (const int s : inst.jobs[static_cast<std::size_t>(i)].successors)
        if (--indegree[static_cast<std::size_t>(s - 1)] == 0) ready.push_back(s - 1);
    }
    if (done == n) return;
    for (std::size_t i = 0; i < n; ++i)
      if (indegree[i] > 0)
        fail(inst.jobs[i].precedence_line, 1, "the precedence relations have a cycle through job " + std::to_string(i + 1));
  }

  std::string file_;
  std::vector<Line> lines_;
  int capacity_line_{0};
};

}  // namespace

Instance parse_psplib(std::istream& in, const std::string& file) { return Reader(in, file).read(); }

Instance parse_psplib_file(const std::string& path) {
  // The largest PSPLIB instances (j120) are about 20 kB; a MiB is plenty and bounds the work.
  std::istringstream in(read_input_file(path, 1u << 20));
  return parse_psplib(in, path);
}

}  // namespace demir::psplib
