#pragma once
// Shared by every contract suite: which plugin the suite runs against. A suite's main() reads
//   <suite> --plugin ID [--plugin-dir DIR]... [--fixture FILE] [gtest flags]
// so one program is registered with CTest once per plugin (the gz-physics pattern), and an
// outside author runs the installed suite against their own plugin the same way.
#include <demir/plugin/loader.hpp>

#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

namespace demir::contract {

struct PluginUnderTest {
  std::string id;
  std::vector<std::filesystem::path> dirs;  // searched before the default path
  std::string fixture;  // suites that need what only the author knows (a task's relinfo) read it from here

  static PluginUnderTest& get() {
    static PluginUnderTest p;
    return p;
  }
  [[nodiscard]] std::unique_ptr<PluginLoader> loader() const {
    auto path = dirs;
    for (auto& d : PluginLoader::default_search_path()) path.push_back(d);
    return std::make_unique<PluginLoader>(path);
  }
};

// Parses --plugin / --plugin-dir, leaving the rest to GoogleTest. Returns false on bad usage.
inline bool parse_contract_args(int& argc, char** argv, const char* suite) {
  auto& p = PluginUnderTest::get();
  int out = 1;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--plugin") == 0 && i + 1 < argc) {
      p.id = argv[++i];
    } else if (std::strcmp(argv[i], "--plugin-dir") == 0 && i + 1 < argc) {
      p.dirs.emplace_back(argv[++i]);
    } else if (std::strcmp(argv[i], "--fixture") == 0 && i + 1 < argc) {
      p.fixture = argv[++i];
    } else {
      argv[out++] = argv[i];
    }
  }
  argc = out;
  if (p.id.empty()) {
    std::cerr << "usage: " << suite << " --plugin ID [--plugin-dir DIR]... [--fixture FILE] [gtest options]\n";
    return false;
  }
  return true;
}

}  // namespace demir::contract

// The main() of a contract suite.
#define DEMIR_CONTRACT_MAIN(SUITE)                                                    \
  int main(int argc, char** argv) {                                                   \
    if (!::demir::contract::parse_contract_args(argc, argv, SUITE)) return 2;         \
    ::testing::InitGoogleTest(&argc, argv);                                           \
    return RUN_ALL_TESTS();                                                           \
  }
