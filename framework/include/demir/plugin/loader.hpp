#pragma once
// Finds plugins by id on a search path, checks the handshake and the kind, and creates them.
// Refusals are PluginErrors that say which id was asked for, which file, what mismatched, the
// folders searched, and which ids exist (with the nearest suggested). It never crashes on a bad
// file: a library that cannot be loaded is reported, not used.
#include <demir/config/params.hpp>
#include <demir/core/error.hpp>
#include <demir/plugin/plugin.hpp>

#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace demir {

struct PluginRecord {
  std::filesystem::path file;
  plugin::Kind kind{};
  std::string id, version, description, example_yaml, demir_version;
};

struct PluginRejection {
  std::filesystem::path file;
  std::string reason;
};

class DEMIR_API PluginLoader {
 public:
  // DEMIR_PLUGIN_PATH (colon-separated, searched first), the build tree's plugin folder, and the
  // install prefix's lib/demir/plugins (found relative to the kernel library, then the prefix).
  static std::vector<std::filesystem::path> default_search_path();

  PluginLoader();  // default_search_path()
  explicit PluginLoader(std::vector<std::filesystem::path> search_path);
  ~PluginLoader();
  PluginLoader(const PluginLoader&) = delete;
  PluginLoader& operator=(const PluginLoader&) = delete;

  [[nodiscard]] const std::vector<std::filesystem::path>& search_path() const { return path_; }
  // Every usable plugin found, sorted by kind then id. Scans on first use.
  [[nodiscard]] const std::vector<PluginRecord>& plugins();
  // Files that look like plugins but were refused, with the reason.
  [[nodiscard]] const std::vector<PluginRejection>& rejected();
  // The record for (kind, id); throws PluginError explaining what exists instead.
  const PluginRecord& find(plugin::Kind kind, const std::string& id);
  // Any kind; throws PluginError when absent.
  const PluginRecord& find(const std::string& id);

  // The plugin's own check of a parameter block, building nothing (what `demir validate` runs):
  // throws the InputError the plugin refuses `params` with.
  void validate_params(plugin::Kind kind, const std::string& id, const Params& params);

  // Creates the plugin, after validate_params(); the library stays loaded while the returned
  // object lives.
  std::shared_ptr<Plugin> create(plugin::Kind kind, const std::string& id, const Params& params);

  // Typed creation: T is a kernel interface with `static constexpr plugin::Kind kind`.
  template <class T>
  std::shared_ptr<T> create(const std::string& id, const Params& params) {
    // The kind was checked against the manifest, and the registration macro checked that the
    // class derives from T, so the downcast is safe without RTTI across libraries.
    return std::static_pointer_cast<T>(create(T::kind, id, params));
  }

 private:
  void scan();
  struct Library;
  std::vector<std::filesystem::path> path_;
  bool scanned_{false};
  std::vector<PluginRecord> records_;
  std::vector<PluginRejection> rejected_;
  std::map<std::filesystem::path, std::shared_ptr<Library>> libraries_;
};

// Reads the handshake of one file without keeping it loaded: a record, or a rejection reason.
DEMIR_API bool inspect_plugin(const std::filesystem::path& file, PluginRecord& out, std::string& reason);

}  // namespace demir
