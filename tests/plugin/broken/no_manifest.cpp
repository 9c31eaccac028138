// A shared library that exports no demir manifest at all.
extern "C" __attribute__((visibility("default"))) int demir_something_else() { return 42; }
