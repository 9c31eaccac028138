#pragma once
// A fault planted in a test plugin (tests/errorpaths): with `fail_in: CALL` the plugin throws
// once, on call number `after` + 1 of CALL (`constructor`: at once), what `throw` says:
//   own            an exception class of this library, whose vtable and destructor live here
//   runtime_error  std::runtime_error
//   input          demir::InputError (bad input, as a plugin refusing its parameters)
//   int            an int, which is no std::exception
// Without `fail_in` the plugin works, so each one can stand in for a shipped plugin in a run.
#include <demir/config/params.hpp>

#include <stdexcept>
#include <string>
#include <vector>

namespace {

struct OwnError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class Fault {
 public:
  // Refuses any key but the fault's, and a `throw` it does not know (the plugins' validate_params).
  static void check_params(const demir::Params& params) {
    params.allow({"fail_in", "after", "throw"});
    const std::string kind = params.string("throw", "own");
    if (kind != "own" && kind != "runtime_error" && kind != "input" && kind != "int")
      params.fail("throw", "'throw' must be own, runtime_error, input or int");
    (void)params.string("fail_in", "");
    (void)params.integer("after", 0);
  }

  Fault(const demir::Params& params, std::string plugin) : plugin_(std::move(plugin)) {
    check_params(params);
    call_ = params.string("fail_in", "");
    after_ = params.integer("after", 0);
    kind_ = params.string("throw", "own");
    check("constructor");
  }

  // Counts a call of `call` and throws when the fault is due.
  void check(const char* call) const {
    if (call_ != call || count_++ != after_) return;
    const std::string what = "planted fault in " + plugin_ + " " + call + " (call " + std::to_string(count_) + ")";
    if (kind_ == "runtime_error") throw std::runtime_error(what);
    if (kind_ == "input") throw demir::InputError(what);
    if (kind_ == "int") throw 42;
    throw OwnError(what);
  }

 private:
  std::string plugin_, call_, kind_;
  long after_{0};
  mutable long count_{0};
};

}  // namespace
