#pragma once
// Every simulated run a test makes goes through here: it runs the config into a folder and
// checks the events.jsonl it wrote with the invariant checker (support/invariants.hpp), with
// windows derived from the run's own agent and transport settings. A violation is a test
// failure naming the file and line.
// `#include "support/checked_run.hpp"`, link `demir_test_support`.
#include "support/invariants.hpp"

#include <demir/config/run_config.hpp>
#include <demir/sim/runner.hpp>

#include <filesystem>
#include <optional>
#include <vector>

namespace demir::test {

// The checker's windows for a run of `config` whose transport delivers within `delay` s
// (check::run_windows, the rule `demir campaign` uses too).
InvariantOptions invariant_options(const RunConfig& config, double delay);
// The same with the delay of the config's radio parameters (for runs made by the command line).
InvariantOptions invariant_options(const RunConfig& config);

// Checks a run's events.jsonl; each violation is a non-fatal gtest failure. Returns them.
std::vector<Violation> expect_invariants(const std::filesystem::path& events, const RunConfig& config,
                                         const InvariantOptions& options);

// A folder for a run of the current test, named after it and `tag` (tests run in parallel, each
// in its own process, so a name of the test's own keeps their runs apart).
std::filesystem::path test_out_dir(const std::string& tag);

// Runs `config` into `out` (emptied first; out_dir of `options` is replaced) and checks it. The
// delay comes from the run (RunResult::delivery_delay); `duplicate_window`, when given, replaces
// the default one second two coalitions may overlap.
sim::RunResult run_and_check(const RunConfig& config, sim::RunOptions options, PluginLoader& loader,
                             const std::filesystem::path& out, std::optional<double> duplicate_window = std::nullopt);

}  // namespace demir::test
