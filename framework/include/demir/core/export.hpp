#pragma once
// Symbols of the kernel library that plugins and tools may use. Plugins are built with
// -fvisibility=hidden, so everything they share with the kernel must be marked here.
#if defined(DEMIR_KERNEL_BUILDING)
#define DEMIR_API __attribute__((visibility("default")))
#else
#define DEMIR_API __attribute__((visibility("default")))
#endif
