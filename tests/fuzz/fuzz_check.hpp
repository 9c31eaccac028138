#pragma once
// A property a fuzz target checks on every input it accepts. A violation aborts, which libFuzzer
// records as a crash with the input that caused it (assert() would vanish under NDEBUG).
#include <cstdio>
#include <cstdlib>

#define DEMIR_FUZZ_CHECK(cond)                                                              \
  do {                                                                                      \
    if (!(cond)) {                                                                          \
      std::fprintf(stderr, "%s:%d: fuzz property violated: %s\n", __FILE__, __LINE__, #cond); \
      std::abort();                                                                         \
    }                                                                                       \
  } while (false)
