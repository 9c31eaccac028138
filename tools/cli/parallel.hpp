#pragma once
// Runs independent simulations on a few threads (demir bench, demir campaign). Each thread
// has its own PluginLoader, so runs share nothing but the loaded libraries.
#include <demir/plugin/loader.hpp>

#include <atomic>
#include <cstddef>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace demir::cli {

// Calls work(i, loader) for every i in [0, n), in increasing order of start, on `jobs` threads
// (the calling one included); then done(i), one call at a time, on the thread that ran it.
inline void run_parallel(std::size_t n, int jobs, const std::function<void(std::size_t, PluginLoader&)>& work,
                         const std::function<void(std::size_t)>& done) {
  std::atomic<std::size_t> next{0};
  std::mutex lock;
  auto worker = [&] {
    PluginLoader loader;
    for (std::size_t i; (i = next++) < n;) {
      work(i, loader);
      const std::lock_guard<std::mutex> hold(lock);
      done(i);
    }
  };
  std::vector<std::thread> threads;
  for (int t = 1; t < jobs; ++t) threads.emplace_back(worker);
  worker();
  for (auto& t : threads) t.join();
}

}  // namespace demir::cli
