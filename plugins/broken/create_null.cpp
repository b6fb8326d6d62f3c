// A hand-written entry whose create returns null without a message.
#include "stuntman/plugin.hpp"

namespace {
class Nothing : public stuntman::Actuator {};
void* createNull(char*, size_t) { return nullptr; }
const StuntmanTypeInfo kTypes[] = {{STUNTMAN_KIND_ACTUATOR, "null_actuator", "its create returns null", &createNull,
                                    &stuntman::detail::destroyInstance<Nothing>, nullptr, 0}};
const StuntmanPluginInfo kInfo = {STUNTMAN_PLUGIN_INFO_FIELDS("broken-create-null", "1.0.0", kTypes)};
}  // namespace

extern "C" __attribute__((visibility("default"))) const StuntmanPluginInfo* STUNTMAN_PLUGIN_ENTRY_SYMBOL(void) {
  return &kInfo;
}
