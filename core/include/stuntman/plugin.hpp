// What a plugin author includes: the base classes and the entry macros.
//
//   namespace { const stuntman::ParamDecl kParams[] = {
//       {"friction", STUNTMAN_PARAM_DOUBLE, "0.6", "", 0.0, 5.0, "Coulomb friction coefficient"}}; }
//   STUNTMAN_PLUGIN("contact", "1.0.0",
//       STUNTMAN_TYPE(Actuator, "ground_contact", GroundContact, kParams, "penalty ground contact"))
//
// The macro exports the one C entry symbol; create and destroy catch every exception so that none
// crosses the library boundary.
#pragma once

#include "stuntman/object.hpp"
#include "stuntman/plugin_abi.h"
#include "stuntman/world.hpp"

#include <cstdio>
#include <exception>

namespace stuntman::detail {

template <class T>
void* createInstance(char* error, size_t errorSize) noexcept {
  try {
    return static_cast<Object*>(new T());
  } catch (const std::exception& e) {
    std::snprintf(error, errorSize, "%s", e.what());
  } catch (...) {
    std::snprintf(error, errorSize, "unknown exception");
  }
  return nullptr;
}

template <class T>
void destroyInstance(void* instance) noexcept {
  try {
    delete static_cast<Object*>(instance);
  } catch (...) {
  }
}

template <size_t N>
constexpr uint32_t countOf(const ParamDecl (&)[N]) { return static_cast<uint32_t>(N); }

}  // namespace stuntman::detail

#define STUNTMAN_NO_PARAMS nullptr, 0u

#define STUNTMAN_TYPE_WITH(kindName, typeName, Class, paramsPtr, paramCount, summaryText)          \
  StuntmanTypeInfo {                                                                              \
    static_cast<uint32_t>(::stuntman::Kind::kindName), typeName, summaryText,                     \
        &::stuntman::detail::createInstance<Class>, &::stuntman::detail::destroyInstance<Class>,  \
        paramsPtr, paramCount                                                                     \
  }
#define STUNTMAN_TYPE(kindName, typeName, Class, paramsArray, summaryText) \
  STUNTMAN_TYPE_WITH(kindName, typeName, Class, paramsArray, ::stuntman::detail::countOf(paramsArray), summaryText)
#define STUNTMAN_TYPE_NOPARAMS(kindName, typeName, Class, summaryText) \
  STUNTMAN_TYPE_WITH(kindName, typeName, Class, nullptr, 0u, summaryText)

#define STUNTMAN_PLUGIN_INFO_FIELDS(pluginNameText, versionText, typesArray)                      \
  STUNTMAN_PLUGIN_API_VERSION, sizeof(StuntmanPluginInfo), sizeof(StuntmanTypeInfo),               \
      sizeof(StuntmanParamDecl), sizeof(::stuntman::System), sizeof(::stuntman::Simulator),        \
      sizeof(::stuntman::Actuator), sizeof(::stuntman::Geometry), sizeof(::stuntman::World),       \
      pluginNameText, versionText, typesArray,                                                     \
      static_cast<uint32_t>(sizeof(typesArray) / sizeof(typesArray[0]))

#define STUNTMAN_PLUGIN(pluginNameText, versionText, ...)                                          \
  namespace {                                                                                      \
  const StuntmanTypeInfo stuntmanPluginTypes[] = {__VA_ARGS__};                                    \
  const StuntmanPluginInfo stuntmanPluginInfo = {                                                  \
      STUNTMAN_PLUGIN_INFO_FIELDS(pluginNameText, versionText, stuntmanPluginTypes)};              \
  }                                                                                                \
  extern "C" __attribute__((visibility("default"))) const StuntmanPluginInfo*                     \
  STUNTMAN_PLUGIN_ENTRY_SYMBOL(void) {                                                             \
    return &stuntmanPluginInfo;                                                                    \
  }
