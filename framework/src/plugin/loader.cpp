#include <demir/config/params.hpp>
#include <demir/plugin/loader.hpp>

#include "plugin_boundary.hpp"

#include <boost/dll/runtime_symbol_info.hpp>
#include <boost/dll/shared_library.hpp>

#include <algorithm>
#include <cstdlib>
#include <set>
#include <sstream>

namespace demir {

namespace fs = std::filesystem;
using plugin::Info;
using plugin::Kind;

struct PluginLoader::Library {
  boost::dll::shared_library lib;
  const Info* info{nullptr};
};

namespace {

bool known_kind(Kind k) {
  return k == Kind::task_type || k == Kind::cost_function || k == Kind::tie_break_rule || k == Kind::transport ||
         k == Kind::world_model;
}

// Loads one file and checks its handshake. On success `lib` holds it loaded.
bool open_plugin(const fs::path& file, boost::dll::shared_library& lib, const Info*& info, std::string& reason) {
  try {
    lib.load(file, boost::dll::load_mode::rtld_lazy | boost::dll::load_mode::rtld_local);
  } catch (const std::exception& e) {
    reason = std::string("not a loadable library: ") + e.what();
    return false;
  }
  if (!lib.has(plugin::kInfoSymbol)) {
    reason = std::string("no manifest: the library does not export '") + plugin::kInfoSymbol +
             "' (register the plugin with a DEMIR_REGISTER_* macro)";
    return false;
  }
  try {
    auto& get = lib.get_alias<const Info*()>(plugin::kInfoSymbol);
    info = get();
  } catch (const std::exception& e) {
    reason = std::string("its manifest could not be read: ") + e.what();
    return false;
  }
  if (info == nullptr) {
    reason = "its manifest is null";
    return false;
  }
  if (info->abi_version != plugin::kAbiVersion) {
    reason = "wrong ABI version " + std::to_string(info->abi_version) + " (this demir speaks " +
             std::to_string(plugin::kAbiVersion) + "); rebuild the plugin against this SDK";
    return false;
  }
  if (info->info_size != sizeof(Info)) {
    reason = "manifest size " + std::to_string(info->info_size) + " bytes, expected " + std::to_string(sizeof(Info)) +
             "; rebuild the plugin against this SDK";
    return false;
  }
  if (!known_kind(info->kind)) {
    reason = "unknown plugin kind " + std::to_string(static_cast<unsigned>(info->kind));
    return false;
  }
  if (info->id == nullptr || *info->id == '\0') {
    reason = "its manifest has no id";
    return false;
  }
  if (info->create == nullptr) {
    reason = std::string("plugin '") + info->id + "' has no factory";
    return false;
  }
  if (info->validate_params == nullptr) {
    reason = std::string("plugin '") + info->id + "' has no validate_params";
    return false;
  }
  return true;
}

PluginRecord record_of(const fs::path& file, const Info& info) {
  auto str = [](const char* s) { return s ? std::string(s) : std::string(); };
  return {file, info.kind, str(info.id), str(info.version), str(info.description), str(info.example_yaml),
          str(info.demir_version)};
}

bool looks_like_plugin(const fs::path& p) {
  const std::string name = p.filename().string();
  return name.size() > 3 && name.ends_with(".so");
}

}  // namespace

bool inspect_plugin(const fs::path& file, PluginRecord& out, std::string& reason) {
  boost::dll::shared_library lib;
  const Info* info = nullptr;
  if (!open_plugin(file, lib, info, reason)) return false;
  out = record_of(file, *info);
  return true;
}

std::vector<fs::path> PluginLoader::default_search_path() {
  std::vector<fs::path> out;
  if (const char* env = std::getenv("DEMIR_PLUGIN_PATH")) {
    std::stringstream ss(env);
    std::string part;
    while (std::getline(ss, part, ':'))
      if (!part.empty()) out.emplace_back(part);
  }
  // The kernel's own folder tells a build tree from an install: <build>/lib/libdemir.so sits
  // beside <build>/lib/demir/plugins, and so does <prefix>/lib/libdemir.so. The build tree's
  // folder is searched only when this kernel is the build tree's, so an installed demir never
  // picks up plugins from a build tree that happens to still exist.
  fs::path kernel_dir;
  try {
    kernel_dir = boost::dll::this_line_location().parent_path();
  } catch (const std::exception&) {
  }
  const fs::path build_dir = fs::path(DEMIR_PLUGIN_BUILD_DIR).lexically_normal();
  std::error_code ec;
  if (kernel_dir.empty() ||
      fs::weakly_canonical(kernel_dir / "demir" / "plugins", ec) == fs::weakly_canonical(build_dir, ec))
    out.push_back(build_dir);
  if (!kernel_dir.empty()) out.push_back(kernel_dir / "demir" / "plugins");
  out.emplace_back(DEMIR_PLUGIN_INSTALL_DIR);
  std::vector<fs::path> unique;
  for (auto& p : out) {
    const fs::path norm = p.lexically_normal();
    if (std::find(unique.begin(), unique.end(), norm) == unique.end()) unique.push_back(norm);
  }
  return unique;
}

PluginLoader::PluginLoader() : PluginLoader(default_search_path()) {}
PluginLoader::PluginLoader(std::vector<fs::path> search_path) : path_(std::move(search_path)) {}
PluginLoader::~PluginLoader() = default;

void PluginLoader::scan() {
  if (scanned_) return;
  scanned_ = true;
  for (const auto& dir : path_) {
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) continue;
    std::vector<fs::path> files;
    for (const auto& entry : fs::directory_iterator(dir, ec))
      if (looks_like_plugin(entry.path())) files.push_back(entry.path());
    std::sort(files.begin(), files.end());  // deterministic: the same tree, the same choices
    for (const auto& file : files) {
      auto lib = std::make_shared<Library>();
      std::string reason;
      if (!open_plugin(file, lib->lib, lib->info, reason)) {
        rejected_.push_back({file, reason});
        continue;
      }
      PluginRecord rec = record_of(file, *lib->info);
      const auto clash = std::find_if(records_.begin(), records_.end(),
                                      [&](const PluginRecord& r) { return r.kind == rec.kind && r.id == rec.id; });
      if (clash != records_.end()) {
        rejected_.push_back({file, "duplicate id '" + rec.id + "' (" + plugin::to_string(rec.kind) +
                                       "): already provided by " + clash->file.string() +
                                       ", which comes first on the search path and is used"});
        continue;
      }
      libraries_[file] = lib;
      records_.push_back(std::move(rec));
    }
  }
  std::stable_sort(records_.begin(), records_.end(), [](const PluginRecord& a, const PluginRecord& b) {
    return a.kind != b.kind ? a.kind < b.kind : a.id < b.id;
  });
}

const std::vector<PluginRecord>& PluginLoader::plugins() {
  scan();
  return records_;
}

const std::vector<PluginRejection>& PluginLoader::rejected() {
  scan();
  return rejected_;
}

namespace {

// One line, so it reads like every other refusal: FILE:LINE:COLUMN: no ... plugin with id ...
std::string explain_missing(const std::string& what, const std::string& id, std::vector<std::string> ids,
                            const std::vector<fs::path>& path, const std::vector<PluginRejection>& rejected,
                            const std::string& other_kind_hint) {
  const bool any = what == "any";
  std::string msg = (any ? std::string("no plugin") : "no " + what + " plugin") + " with id '" + id + "'";
  const std::string near = nearest(id, ids);
  if (!near.empty()) msg += "; did you mean '" + near + "'?";
  if (!other_kind_hint.empty()) msg += "; " + other_kind_hint;
  // Nearest first: the one meant is at the front even when there are many.
  std::stable_sort(ids.begin(), ids.end(), [&](const std::string& a, const std::string& b) {
    return edit_distance(id, a) < edit_distance(id, b);
  });
  msg += any ? std::string("; available plugins:") : "; available " + what + " plugins:";
  if (ids.empty()) msg += " (none)";
  for (const auto& i : ids) msg += " " + i;
  msg += "; searched:";
  for (std::size_t i = 0; i < path.size(); ++i) {
    std::error_code ec;
    msg += (i ? ", " : " ") + path[i].string() + (fs::is_directory(path[i], ec) ? "" : " (absent)");
  }
  for (const auto& r : rejected) msg += "; refused " + r.file.string() + ": " + r.reason;
  msg += " (set DEMIR_PLUGIN_PATH to add folders)";
  return msg;
}

}  // namespace

const PluginRecord& PluginLoader::find(Kind kind, const std::string& id) {
  scan();
  std::vector<std::string> ids;
  std::string hint;
  for (const auto& r : records_) {
    if (r.kind == kind && r.id == id) return r;
    if (r.kind == kind) ids.push_back(r.id);
    if (r.kind != kind && r.id == id)
      hint = "'" + id + "' is a " + plugin::to_string(r.kind) + " plugin (" + r.file.string() + "), not a " +
             plugin::to_string(kind);
  }
  std::vector<PluginRejection> relevant;
  for (const auto& r : rejected_) relevant.push_back(r);
  throw PluginError(explain_missing(plugin::to_string(kind), id, ids, path_, relevant, hint));
}

const PluginRecord& PluginLoader::find(const std::string& id) {
  scan();
  const PluginRecord* found = nullptr;
  std::vector<std::string> ids;
  for (const auto& r : records_) {
    ids.push_back(r.id);
    if (r.id != id) continue;
    if (found)
      throw PluginError("plugin id '" + id + "' is ambiguous: it is a " + plugin::to_string(found->kind) + " (" +
                        found->file.string() + ") and a " + plugin::to_string(r.kind) + " (" + r.file.string() +
                        "); name the kind");
    found = &r;
  }
  if (found) return *found;
  throw PluginError(explain_missing("any", id, ids, path_, rejected_, ""));
}

namespace {

// Calls into a plugin: its input errors pass as they are (they say where and what), as copies
// the kernel owns; anything else it throws becomes a PluginError naming the plugin and what it
// failed to do.
template <class F>
void guarded(Kind kind, const std::string& id, const fs::path& file, const char* failed_to, F&& f) {
  const auto failure = [&](const std::string& why) {
    return PluginError(std::string(plugin::to_string(kind)) + " plugin '" + id + "' (" + file.string() + ") failed to " +
                       failed_to + ": " + why);
  };
  try {
    f();
  } catch (const InputErrors& e) {
    throw InputErrors(e.errors());  // copied here: the plugin's own object may die with its library
  } catch (const InputError& e) {
    throw InputError(e);
  } catch (const std::exception& e) {
    throw failure(e.what());
  } catch (...) {
    throw failure("unknown exception");
  }
}

}  // namespace

void PluginLoader::validate_params(Kind kind, const std::string& id, const Params& params) {
  const PluginRecord& rec = find(kind, id);
  const Info& info = *libraries_.at(rec.file)->info;
  guarded(kind, id, rec.file, "check its parameters", [&] { info.validate_params(params); });
}

std::shared_ptr<Plugin> PluginLoader::create(Kind kind, const std::string& id, const Params& params) {
  validate_params(kind, id, params);  // so that a run refuses exactly what validation refuses
  const PluginRecord& rec = find(kind, id);
  std::shared_ptr<Library> lib = libraries_.at(rec.file);
  Plugin* made = nullptr;
  guarded(kind, id, rec.file, "start", [&] { made = lib->info->create(params); });
  if (made == nullptr)
    throw PluginError(std::string(plugin::to_string(kind)) + " plugin '" + id + "' (" + rec.file.string() +
                      ") returned nothing from its factory");
  // The deleter holds the library: it is unloaded only after the object is gone.
  return detail::guard_plugin(kind, id, std::shared_ptr<Plugin>(made, [lib](Plugin* p) { delete p; }));
}

}  // namespace demir
