// Built for a plugin API version that does not exist: must be refused for its version.
#include "stuntman/plugin.hpp"

namespace {
class Nothing : public stuntman::Actuator {};
static_assert(STUNTMAN_PLUGIN_API_VERSION != 999, "the broken plugin needs a version that is not ours");
const StuntmanTypeInfo kTypes[] = {STUNTMAN_TYPE_NOPARAMS(Actuator, "broken_version_actuator", Nothing, "never loads")};
const StuntmanPluginInfo kInfo = {STUNTMAN_PLUGIN_INFO_FIELDS("broken-api-version", "1.0.0", kTypes)};
StuntmanPluginInfo withWrongVersion() {
  StuntmanPluginInfo info = kInfo;
  info.apiVersion = 999;  // (the tests expect this number)
  return info;
}
const StuntmanPluginInfo kWrong = withWrongVersion();
}  // namespace

extern "C" __attribute__((visibility("default"))) const StuntmanPluginInfo* STUNTMAN_PLUGIN_ENTRY_SYMBOL(void) {
  return &kWrong;
}
