#pragma once
// Draws a campaign's runs (docs/reliability.md has the ranges). Run i of campaign seed S is a
// function of (S, i) alone: the same campaign is the same runs whatever --jobs, and any one run
// can be drawn again without the others.
#include <demir/campaign/run_spec.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace demir::campaign {

struct GeneratorOptions {
  // Worlds drawn with weights kinematic 4, abstract 4, box2d 1 (physics is slower and is
  // the share that checks a world with contacts); radio kinds uniformly.
  std::vector<std::string> worlds{"kinematic", "abstract", "box2d"};
  std::vector<std::string> radios{"ideal", "clean", "loss", "delay", "range", "mixed"};
  int min_tasks{1}, max_tasks{6};
  int min_robots{2}, max_robots{5};
  double failure_share{0.5};  // the share of runs in which robots crash
  double bound_factor{1.0};   // multiplies the time bound (experiments; < 1 makes runs miss it)
};

inline const std::vector<std::string> kWorlds{"kinematic", "abstract", "box2d"};
inline const std::vector<std::string> kRadios{"ideal", "clean", "loss", "delay", "range", "mixed"};

// Throws std::invalid_argument for options outside their ranges (an unknown world or radio,
// min > max, no task or no robot).
void check(const GeneratorOptions& options);

[[nodiscard]] RunSpec generate(std::uint64_t campaign_seed, std::size_t index, const GeneratorOptions& options);

}  // namespace demir::campaign
