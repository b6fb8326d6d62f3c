// Provides a type name another library already provides: must be refused, naming both files.
#include "stuntman/plugin.hpp"

namespace {
class Nothing : public stuntman::Actuator {};
}  // namespace

STUNTMAN_PLUGIN("broken-duplicate-type", "1.0.0",
                STUNTMAN_TYPE_NOPARAMS(Actuator, "throwing_actuator", Nothing, "a second type of the same name"))
