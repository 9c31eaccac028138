// PSPLIB files as `demir import` reads them: `.sm` instances (parse_psplib) and the reference
// makespan tables (OptimumTable::parse), both plain text, so one input feeds both. Bad input
// must be refused with InputError; what is accepted must be self-consistent.
#include "fuzz_check.hpp"

#include <demir/psplib/instance.hpp>
#include <demir/psplib/optimum.hpp>

#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

namespace {

void optimum_table(const std::string& text) {
  std::istringstream in(text);
  try {
    const auto table = demir::psplib::OptimumTable::parse(in, "fuzz-input-opt.sm");
    DEMIR_FUZZ_CHECK(table.size() >= 1);  // a file without rows is refused
  } catch (const demir::InputError& e) {
    DEMIR_FUZZ_CHECK(!e.message().empty());
  }
  // Instance names come from file names, which a user also chooses: only the sanitizers judge
  // this one (a name like "j301_-1" gives the key (1, -1), which matches no row: harmless).
  static_cast<void>(demir::psplib::instance_key(text.substr(0, 64)));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  optimum_table(text);
  std::istringstream in(text);
  try {
    const demir::psplib::Instance inst = demir::psplib::parse_psplib(in, "fuzz-input.sm");
    for (std::size_t i = 0; i < inst.jobs.size(); ++i) {
      const auto& job = inst.jobs[i];
      DEMIR_FUZZ_CHECK(job.number == static_cast<int>(i) + 1);
      DEMIR_FUZZ_CHECK(job.requests.size() == inst.resources());
      for (const int s : job.successors)
        DEMIR_FUZZ_CHECK(s >= 1 && static_cast<std::size_t>(s) <= inst.jobs.size());
    }
  } catch (const demir::InputError& e) {
    DEMIR_FUZZ_CHECK(!e.message().empty());
  }
  return 0;
}
