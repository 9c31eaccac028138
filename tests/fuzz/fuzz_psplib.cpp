// PSPLIB `.sm` instances (demir::psplib::parse_psplib, as `demir import` reads them). Bad input
// must be refused with InputError; an accepted instance must be self-consistent.
#include "fuzz_check.hpp"

#include <demir/psplib/instance.hpp>

#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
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
