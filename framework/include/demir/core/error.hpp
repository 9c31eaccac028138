#pragma once
// Errors that carry where in an input file they come from, so every refusal reads
// `FILE:LINE:COLUMN: message`, as compilers print them.
#include <demir/core/export.hpp>

#include <stdexcept>
#include <string>
#include <vector>

namespace demir {

struct SourceLocation {
  std::string file;  // empty when the input did not come from a file
  int line{0};       // 1-based; 0 when unknown
  int column{0};     // 1-based; 0 when unknown

  [[nodiscard]] DEMIR_API std::string str() const;  // "file:line:column" (parts omitted when unknown)
};

// Bad input: a config, a mission, a plugin parameter. The CLI maps it to exit status 2.
class DEMIR_API InputError : public std::runtime_error {
 public:
  InputError(SourceLocation where, const std::string& message);
  explicit InputError(const std::string& message);
  [[nodiscard]] const SourceLocation& where() const noexcept { return where_; }
  [[nodiscard]] const std::string& message() const noexcept { return message_; }

 private:
  SourceLocation where_;
  std::string message_;
};

// A plugin could not be found, loaded, or created. Carries the loader's whole explanation.
class DEMIR_API PluginError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Several input errors found in one pass, so a user fixes them all at once.
class DEMIR_API InputErrors : public std::runtime_error {
 public:
  explicit InputErrors(std::vector<InputError> errors);
  [[nodiscard]] const std::vector<InputError>& errors() const noexcept { return errors_; }

 private:
  std::vector<InputError> errors_;
};

// Levenshtein distance, used to suggest the nearest valid key or id.
DEMIR_API std::size_t edit_distance(const std::string& a, const std::string& b);
// The candidate nearest to `word`, or "" when none is close enough to be a plausible typo.
DEMIR_API std::string nearest(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace demir
