#include <demir/psplib/optimum.hpp>

#include <cctype>
#include <charconv>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

namespace demir::psplib {

namespace {

// The leading integers of a line, up to the first token that is not one.
std::vector<long> leading_integers(const std::string& line) {
  std::istringstream in(line);
  std::vector<long> out;
  std::string tok;
  while (in >> tok) {
    long v = 0;
    const auto [ptr, ec] = std::from_chars(tok.data(), tok.data() + tok.size(), v);
    if (ec != std::errc() || ptr != tok.data() + tok.size()) break;
    out.push_back(v);
  }
  return out;
}

}  // namespace

OptimumTable OptimumTable::parse(std::istream& in, const std::string& file) {
  OptimumTable t;
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    const auto v = leading_integers(line);
    if (v.size() < 3) continue;
    if (v[0] < 1 || v[1] < 1 || v[2] < 0 || v[0] > 1000000 || v[1] > 1000000 || v[2] > 1000000000)
      throw InputError(SourceLocation{file, n, 1}, "expected 'parameter instance makespan' with parameter, instance >= 1 "
                                                   "and makespan >= 0");
    const auto key = std::make_pair(static_cast<int>(v[0]), static_cast<int>(v[1]));
    if (!t.rows_.emplace(key, static_cast<int>(v[2])).second)
      throw InputError(SourceLocation{file, n, 1}, "duplicate row for parameter " + std::to_string(v[0]) + " instance " +
                                                       std::to_string(v[1]));
  }
  if (t.rows_.empty())
    throw InputError(SourceLocation{file, 0, 0}, "no rows 'parameter instance makespan': is this a PSPLIB optimum file?");
  return t;
}

OptimumTable OptimumTable::parse_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(SourceLocation{path, 0, 0}, "cannot open PSPLIB optimum file");
  return parse(in, path);
}

std::optional<int> OptimumTable::makespan(int parameter, int instance) const {
  const auto it = rows_.find({parameter, instance});
  if (it == rows_.end()) return std::nullopt;
  return it->second;
}

std::optional<int> OptimumTable::makespan(const std::string& instance_name) const {
  const auto key = instance_key(instance_name);
  if (!key) return std::nullopt;
  return makespan(key->first, key->second);
}

std::optional<std::pair<int, int>> instance_key(const std::string& name) {
  const std::string stem = std::filesystem::path(name).stem().string();
  const auto us = stem.rfind('_');
  if (us == std::string::npos || us + 1 >= stem.size()) return std::nullopt;
  const std::string inst = stem.substr(us + 1);
  // The parameter is the digits before '_' that follow the set's own digits ("j30" + "12"):
  // PSPLIB names are j<size><parameter>, and the set size is j30/j60/j90/j120.
  std::size_t start = 0;
  while (start < us && !std::isdigit(static_cast<unsigned char>(stem[start]))) ++start;
  std::string digits = stem.substr(start, us - start);
  for (const char* set : {"120", "30", "60", "90"})
    if (digits.starts_with(set) && digits.size() > std::string(set).size()) {
      digits = digits.substr(std::string(set).size());
      break;
    }
  int p = 0, i = 0;
  const auto [pe, pc] = std::from_chars(digits.data(), digits.data() + digits.size(), p);
  const auto [ie, ic] = std::from_chars(inst.data(), inst.data() + inst.size(), i);
  if (pc != std::errc() || ic != std::errc() || pe != digits.data() + digits.size() || ie != inst.data() + inst.size() ||
      digits.empty())
    return std::nullopt;
  return std::make_pair(p, i);
}

}  // namespace demir::psplib
