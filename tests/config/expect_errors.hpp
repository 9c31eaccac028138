#pragma once
// Test helpers: run a loader, collect the input errors it throws, find one by place and text.
#include <demir/core/error.hpp>

#include <gtest/gtest.h>

#include <functional>
#include <string>
#include <vector>

namespace demir::test {

inline std::vector<InputError> errors_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputErrors& e) {
    return e.errors();
  } catch (const InputError& e) {
    return {e};
  }
  return {};
}

inline std::string listing(const std::vector<InputError>& errors) {
  std::string s;
  for (const auto& e : errors) s += std::string("\n  ") + e.what();
  return s.empty() ? "\n  (no error)" : s;
}

// One of `errors` is at line:column and its message contains `text`.
inline ::testing::AssertionResult has_error(const std::vector<InputError>& errors, int line, int column,
                                            const std::string& text) {
  for (const auto& e : errors)
    if (e.where().line == line && e.where().column == column && e.message().find(text) != std::string::npos)
      return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "no error at " << line << ":" << column << " containing \"" << text
                                       << "\"; errors were:" << listing(errors);
}

}  // namespace demir::test
