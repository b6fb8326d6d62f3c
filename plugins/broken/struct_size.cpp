// Claims a stuntman::Actuator of another size, as a plugin built against other headers would.
#include "stuntman/plugin.hpp"

namespace {
class Nothing : public stuntman::Actuator {};
const StuntmanTypeInfo kTypes[] = {STUNTMAN_TYPE_NOPARAMS(Actuator, "broken_size_actuator", Nothing, "never loads")};
const StuntmanPluginInfo kInfo = {STUNTMAN_PLUGIN_INFO_FIELDS("broken-struct-size", "1.0.0", kTypes)};
StuntmanPluginInfo withWrongSize() {
  StuntmanPluginInfo info = kInfo;
  info.sizeofActuator += 8;
  return info;
}
const StuntmanPluginInfo kWrong = withWrongSize();
}  // namespace

extern "C" __attribute__((visibility("default"))) const StuntmanPluginInfo* STUNTMAN_PLUGIN_ENTRY_SYMBOL(void) {
  return &kWrong;
}
