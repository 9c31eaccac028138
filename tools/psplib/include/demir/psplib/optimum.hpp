#pragma once
// The PSPLIB reference makespans (`j30opt.sm`, `j30hrs.sm`): rows `parameter instance makespan
// [cpu]` after a header. Instance `j30{P}_{I}.sm` is row (P, I).
#include <demir/core/error.hpp>

#include <istream>
#include <map>
#include <optional>
#include <string>
#include <utility>

namespace demir::psplib {

class OptimumTable {
 public:
  // Every line starting with three integers is a row; other lines (the header) are skipped.
  static OptimumTable parse(std::istream& in, const std::string& file);
  static OptimumTable parse_file(const std::string& path);

  [[nodiscard]] std::optional<int> makespan(int parameter, int instance) const;
  // By instance name or file name: "j301_1", "j301_1.sm", ".../j3048_10.sm" → (1, 1), (48, 10).
  [[nodiscard]] std::optional<int> makespan(const std::string& instance_name) const;
  [[nodiscard]] std::size_t size() const { return rows_.size(); }

 private:
  std::map<std::pair<int, int>, int> rows_;
};

// (parameter, instance) from a name like "j3012_7": the last two integers, split at '_'.
std::optional<std::pair<int, int>> instance_key(const std::string& name);

}  // namespace demir::psplib
