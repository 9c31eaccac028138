#pragma once
// Which allocator serves this process: `demir --version` says it, since it changes run times
// (docs/performance.md, Allocator).
#include <string>

namespace demir::cli {
std::string allocator();
}
