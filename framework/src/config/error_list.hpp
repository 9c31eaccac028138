#pragma once
// Collects the InputErrors of one file so a user sees all problems at once, not one per run.
#include <demir/core/error.hpp>

#include <utility>
#include <vector>

namespace demir::detail {

class ErrorList {
 public:
  // Runs `f`; an input error it throws is recorded instead of propagated. True when none.
  template <class F>
  bool attempt(F&& f) {
    try {
      std::forward<F>(f)();
      return true;
    } catch (const InputErrors& e) {
      for (const auto& x : e.errors()) errors_.push_back(x);
    } catch (const InputError& e) {
      errors_.push_back(e);
    }
    return false;
  }
  void add(InputError e) { errors_.push_back(std::move(e)); }
  void add(const std::vector<InputError>& more) { errors_.insert(errors_.end(), more.begin(), more.end()); }
  [[nodiscard]] bool empty() const { return errors_.empty(); }
  [[nodiscard]] std::size_t size() const { return errors_.size(); }
  void throw_if_any() {
    if (!errors_.empty()) throw InputErrors(std::move(errors_));
  }

 private:
  std::vector<InputError> errors_;
};

}  // namespace demir::detail
