// Loads fine, but its actuator's constructor throws: creating it must fail cleanly, with the text.
#include "stuntman/plugin.hpp"

#include <stdexcept>

namespace {
class Throws : public stuntman::Actuator {
 public:
  Throws() { throw std::runtime_error("this actuator always throws in its constructor"); }
};
}  // namespace

STUNTMAN_PLUGIN("broken-create-throws", "1.0.0",
                STUNTMAN_TYPE_NOPARAMS(Actuator, "throwing_actuator", Throws, "its create always throws"))
