// Uses a function that no library defines: dlopen with RTLD_NOW must fail, and the loader must
// pass dlerror's text on.
#include "stuntman/plugin.hpp"

extern "C" int stuntman_function_nobody_defines(int);

namespace {
class Uses : public stuntman::Actuator {
 public:
  Uses() { value_ = stuntman_function_nobody_defines(1); }

 private:
  int value_ = 0;
};
}  // namespace

STUNTMAN_PLUGIN("broken-unresolved", "1.0.0",
                STUNTMAN_TYPE_NOPARAMS(Actuator, "unresolved_actuator", Uses, "needs a missing symbol"))
