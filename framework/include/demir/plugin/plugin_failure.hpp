#pragma once
// A plugin threw from one of its calls something other than bad input: a fault in the plugin,
// not in the user's files. The plugin boundary (the loader's wrapper around every plugin
// object) raises it in the kernel, so it stays valid after the plugin's library is gone; the
// runner stops and keeps what it recorded; the CLI prints it and exits with status 1.
#include <demir/core/export.hpp>

#include <stdexcept>
#include <string>

namespace demir {

class DEMIR_API PluginFailure : public std::runtime_error {
 public:
  // Reads "<kind> plugin '<id>' failed in <call>: <what>".
  PluginFailure(const std::string& kind, const std::string& id, const std::string& call, const std::string& what);
  PluginFailure(const PluginFailure&) = default;
  PluginFailure& operator=(const PluginFailure&) = default;
  ~PluginFailure() override;
  [[nodiscard]] const std::string& kind() const noexcept { return kind_; }
  [[nodiscard]] const std::string& id() const noexcept { return id_; }
  [[nodiscard]] const std::string& call() const noexcept { return call_; }

 private:
  std::string kind_, id_, call_;
};

}  // namespace demir
