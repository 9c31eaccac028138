// `demir keys generate`: check every id and file first, then write each pair.
#include "security/key_files.hpp"

#include "security/curve_key.hpp"

#include <demir/core/error.hpp>

#include <algorithm>
#include <set>

namespace demir::distributed {

namespace fs = std::filesystem;

std::vector<fs::path> generate_key_files(const fs::path& dir, const std::vector<std::string>& ids, bool force) {
  std::vector<InputError> errs;
  if (ids.empty()) errs.emplace_back("nothing to generate: give --world, --robots ID... or --config CONFIG");
  std::set<std::string> seen;
  for (const auto& id : ids) {
    const bool bad_char = std::any_of(id.begin(), id.end(), [](char c) {
      return c == '/' || c == '\\' || static_cast<unsigned char>(c) <= 0x20 || c == 0x7f;
    });
    if (id.empty() || id == "." || id == ".." || bad_char)
      errs.emplace_back("'" + id + "' cannot name key files (no '/', spaces or control characters; not '.' or '..')");
    else if (!seen.insert(id).second)
      errs.emplace_back("'" + id + "' is named twice");
  }
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec))
    errs.emplace_back(dir.string() + ": exists and is not a folder");
  else if (!force && errs.empty())
    for (const auto& id : ids)
      for (const char* ext : {".key", ".pub"}) {
        const fs::path f = dir / (id + ext);
        if (fs::exists(fs::symlink_status(f, ec)))
          errs.emplace_back(f.string() + ": already exists; not overwritten (use --force to replace the key pair)");
      }
  if (!errs.empty()) throw InputErrors(std::move(errs));

  if (!fs::exists(dir, ec)) {
    fs::create_directories(dir, ec);
    if (ec) throw InputError(dir.string() + ": cannot create the folder: " + ec.message());
    fs::permissions(dir, fs::perms::owner_all, ec);  // it holds secrets
  }
  std::vector<fs::path> written;
  for (const auto& id : ids) {
    write_curve_keypair(dir, id, generate_curve_keypair(), force);
    written.push_back(dir / (id + ".key"));
    written.push_back(dir / (id + ".pub"));
  }
  return written;
}

}  // namespace demir::distributed
