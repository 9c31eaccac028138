#pragma once
// A PSPLIB single-mode RCPSP instance (`.sm`, Kolisch & Sprecher 1996): jobs with durations,
// per-period requests of renewable resources, and precedence; the resources' capacities.
// Read by parse_psplib(); every refusal names FILE:LINE and what was expected.
#include <demir/core/error.hpp>

#include <istream>
#include <string>
#include <vector>

namespace demir::psplib {

struct Job {
  int number{0};                 // 1-based, as in the file
  int duration{0};               // periods
  std::vector<int> requests;     // per renewable resource, units per period
  std::vector<int> successors;   // job numbers
  int line{0};                   // of its REQUESTS/DURATIONS row
  int precedence_line{0};        // of its PRECEDENCE RELATIONS row
};

struct Instance {
  std::string name;              // file stem, e.g. "j301_1"
  std::string file;
  int horizon{0};                // the file's trivial upper bound
  std::vector<Job> jobs;         // jobs[i].number == i + 1; job 1 the source, the last the sink
  std::vector<int> capacities;   // per renewable resource
  int capacities_line{0};        // the line of the file that gives them

  [[nodiscard]] std::size_t resources() const { return capacities.size(); }
};

Instance parse_psplib(std::istream& in, const std::string& file);
Instance parse_psplib_file(const std::string& path);

}  // namespace demir::psplib
