#pragma once
// "a,b,,c" -> {a, b, c}: the comma-separated list options of demir bench and demir campaign.
#include <string>
#include <vector>

namespace demir::cli {

inline std::vector<std::string> split_list(const std::string& s) {
  std::vector<std::string> out;
  std::string cur;
  for (const char c : s + ",") {
    if (c != ',') {
      cur += c;
    } else if (!cur.empty()) {
      out.push_back(cur);
      cur.clear();
    }
  }
  return out;
}

}  // namespace demir::cli
