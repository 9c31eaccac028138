#include <demir/control/controller.hpp>

namespace demir::control {

// One home for the vtable: the kernel library.
Controller::~Controller() = default;

}  // namespace demir::control
