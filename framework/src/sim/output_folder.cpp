#include <demir/sim/output_folder.hpp>

#include <demir/core/error.hpp>

#include <fstream>
#include <utility>

namespace demir::sim {

namespace fs = std::filesystem;

const std::vector<std::string>& output_names() {
  static const std::vector<std::string> names{"events.jsonl", "summary.json", "trajectories.csv", "distributed.json",
                                              "agents"};
  return names;
}

namespace {

// What an output of demir's starts with, so a folder an older demir wrote (before the marker)
// is still recognised as demir's. An empty file holds nothing to lose.
bool written_by_demir(const fs::path& file, const std::string& name) {
  std::error_code ec;
  if (name == "agents") {
    for (const auto& e : fs::directory_iterator(file, ec))
      if (e.path().extension() != ".log") return false;
    return !ec;
  }
  static const std::vector<std::pair<std::string, std::string>> starts{
      {"events.jsonl", "{\"t\":"}, {"summary.json", "{\n  \"achieved\":"}, {"trajectories.csv", "t,robot,x,y,heading\n"},
      {"distributed.json", "{\n  \"endpoint\":"}};
  std::ifstream in(file, std::ios::binary);
  std::string head(32, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(in.gcount()));
  if (head.empty()) return true;
  for (const auto& [n, start] : starts)
    if (n == name) return head.rfind(start, 0) == 0;
  return false;
}

}  // namespace

void claim_output_folder(const fs::path& dir, bool overwrite) {
  const std::string where = "output folder '" + dir.string() + "'";
  std::error_code ec;
  const auto st = fs::symlink_status(dir, ec);
  if (fs::exists(st) && !fs::is_directory(fs::status(dir, ec)))
    throw InputError(where + " exists and is not a folder");
  const bool marked = fs::is_regular_file(fs::symlink_status(dir / kOutputMarker, ec));
  for (const auto& name : output_names()) {
    const auto s = fs::symlink_status(dir / name, ec);
    if (!fs::exists(s) && !fs::is_symlink(s)) continue;
    const bool folder = name == "agents";
    if (fs::is_symlink(s) || (folder ? !fs::is_directory(s) : !fs::is_regular_file(s))) {
      const std::string what = fs::is_symlink(s) ? "a link" : folder ? "not a folder" : "not a regular file";
      throw InputError(where + ": '" + name + "' is " + what + "; demir writes its own " + name +
                       " there and will not write through it (remove it or choose another folder)");
    }
    if (!marked && !overwrite && !written_by_demir(dir / name, name))
      throw InputError(where + " already holds '" + name + "', and demir did not write it (no " + kOutputMarker +
                       " marker there); choose another folder, or give --overwrite to replace demir's files in it");
  }
  fs::create_directories(dir, ec);
  if (ec) throw InputError("cannot create " + where + ": " + ec.message());
  if (!marked) {
    std::ofstream marker(dir / kOutputMarker);
    marker << "demir writes its run outputs here; the next run into this folder replaces them\n";
    if (!marker) throw InputError("cannot write to " + where);
  }
}

}  // namespace demir::sim
