cmake_minimum_required(VERSION 3.25)
project(demir VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Distributed multi-robot task allocation for interrelated, resource-constrained tasks")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(DEMIR_WERROR "Treat warnings as errors (on in CI)" OFF)
option(DEMIR_BUILD_TESTS "Build the test suite" ON)
option(DEMIR_BUILD_BENCH "Build the benchmarks" ON)
option(DEMIR_BUILD_FUZZ "Build libFuzzer targets (needs clang)" OFF)
option(DEMIR_SANITIZE "Build everything with AddressSanitizer, UndefinedBehaviorSanitizer and LeakSanitizer" OFF)

include(GNUInstallDirs)
list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake ${CMAKE_CURRENT_SOURCE_DIR}/sdk/cmake)
include(DemirWarnings)
if(DEMIR_SANITIZE)
  # Every target, plugins included (they are loaded into sanitized executables), and no
  # recovery: a finding fails the test that caused it (docs/testing.md, "Sanitizers").
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# Every plugin lands in one folder of the build tree, which the loader searches first.
set(DEMIR_PLUGIN_BUILD_DIR ${CMAKE_BINARY_DIR}/lib/demir/plugins)
set(DEMIR_PLUGIN_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/demir/plugins)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

find_package(Boost 1.74 REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(spdlog REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Protobuf REQUIRED)
# ISA-L's CRC-32 (the wire frame's checksum; the same CRC as zlib's): SIMD, several times faster
# than zlib's on the ~100-byte messages every robot sends (docs/protocol.md, Frame).
find_package(PkgConfig REQUIRED)
pkg_check_modules(ISAL REQUIRED IMPORTED_TARGET libisal)
# GoogleTest is needed even without the test suite: the SDK's contract suites are gtest programs.
find_package(GTest REQUIRED)
include(GoogleTest)
if(DEMIR_BUILD_TESTS)
  enable_testing()
endif()

add_subdirectory(framework)
add_subdirectory(sdk)
add_subdirectory(plugins)
add_subdirectory(tools)

if(DEMIR_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(DEMIR_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
if(DEMIR_BUILD_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

include(DemirInstall)
