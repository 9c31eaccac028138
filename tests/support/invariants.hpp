#pragma once
// The run-invariant checker is product code (demir/check/invariants.hpp, in libdemir): the
// tests keep their names for it.
#include <demir/check/invariants.hpp>

namespace demir::test {
using check::check_invariants;
using check::format_violations;
using check::InvariantOptions;
using check::Violation;
}  // namespace demir::test
