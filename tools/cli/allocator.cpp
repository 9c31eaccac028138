#include "allocator.hpp"

#include <cstdlib>

#ifdef DEMIR_WITH_MIMALLOC
#include <mimalloc.h>
#endif

namespace demir::cli {

std::string allocator() {
#ifdef DEMIR_WITH_MIMALLOC
  // Linked is not enough: malloc is mimalloc's only if it came before libc in the link.
  auto* p = static_cast<char*>(std::malloc(16));
  if (p != nullptr) *p = 0;
  const bool serving = p != nullptr && mi_is_in_heap_region(p);
  std::free(p);
  const int v = mi_version();
  const std::string version = std::to_string(v / 100) + "." + std::to_string(v / 10 % 10) + "." + std::to_string(v % 10);
  return serving ? "mimalloc " + version : "system (mimalloc " + version + " linked but not serving malloc)";
#else
  return "system";
#endif
}

}  // namespace demir::cli
