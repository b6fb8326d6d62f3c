/* The plugin ABI: what a Stuntman plugin library exports, as plain C data.
 *
 * Each plugin shared library exports exactly one C function, STUNTMAN_PLUGIN_ENTRY_SYMBOL, that
 * returns a pointer to a static StuntmanPluginInfo. The loader refuses the library unless the API
 * version and every recorded struct size equal its own: a library built against another SDK is
 * refused with a message, never run. Types are created and destroyed through the library's own
 * functions, which never let an exception out (errors come back as text in `error`).
 *
 * Bump STUNTMAN_PLUGIN_API_VERSION whenever anything a plugin compiles against changes layout:
 * these structs, or the C++ base classes of object.hpp and the headers it includes. */
#ifndef STUNTMAN_PLUGIN_ABI_H
#define STUNTMAN_PLUGIN_ABI_H

#include <stddef.h>
#include <stdint.h>

#define STUNTMAN_PLUGIN_API_VERSION 2u
#define STUNTMAN_PLUGIN_ENTRY_SYMBOL stuntman_plugin_entry
#define STUNTMAN_PLUGIN_ENTRY_NAME "stuntman_plugin_entry"

#ifdef __cplusplus
extern "C" {
#endif

/* The four kinds of object a plugin may provide (DANCE's base classes). */
typedef enum StuntmanKind {
  STUNTMAN_KIND_SYSTEM = 1,
  STUNTMAN_KIND_SIMULATOR = 2,
  STUNTMAN_KIND_ACTUATOR = 3,
  STUNTMAN_KIND_GEOMETRY = 4
} StuntmanKind;

/* Parameter value types, as written in a scene file. */
typedef enum StuntmanParamType {
  STUNTMAN_PARAM_DOUBLE = 1,
  STUNTMAN_PARAM_INT = 2,
  STUNTMAN_PARAM_BOOL = 3,
  STUNTMAN_PARAM_STRING = 4,
  STUNTMAN_PARAM_VEC3 = 5,        /* [x, y, z] */
  STUNTMAN_PARAM_DOUBLE_LIST = 6, /* [a, b, ...] */
  STUNTMAN_PARAM_STRING_LIST = 7, /* [a, b, ...] */
  STUNTMAN_PARAM_PATH = 8,        /* a file, resolved relative to the scene file */
  STUNTMAN_PARAM_NODE = 9         /* any YAML; the type checks it itself */
} StuntmanParamType;

/* One declared parameter. A null defaultValue means the parameter is required. */
typedef struct StuntmanParamDecl {
  const char* name;
  uint32_t type;             /* StuntmanParamType */
  const char* defaultValue;  /* YAML text, or NULL when required */
  const char* units;         /* "m", "N/m", "rad", "" ... */
  double minValue;           /* inclusive range for numbers; min > max means unbounded */
  double maxValue;
  const char* help;          /* one line */
} StuntmanParamDecl;

/* Creates an instance; returns NULL and writes a message into error on failure. */
typedef void* (*StuntmanCreateFn)(char* error, size_t errorSize);
typedef void (*StuntmanDestroyFn)(void* instance);

typedef struct StuntmanTypeInfo {
  uint32_t kind; /* StuntmanKind */
  const char* name;
  const char* summary;
  StuntmanCreateFn create;
  StuntmanDestroyFn destroy;
  const StuntmanParamDecl* params;
  uint32_t paramCount;
} StuntmanTypeInfo;

typedef struct StuntmanPluginInfo {
  uint32_t apiVersion;
  /* Sizes as the plugin saw them at compile time; all must match the loader's. */
  uint32_t sizeofPluginInfo;
  uint32_t sizeofTypeInfo;
  uint32_t sizeofParamDecl;
  uint32_t sizeofSystem;
  uint32_t sizeofSimulator;
  uint32_t sizeofActuator;
  uint32_t sizeofGeometry;
  uint32_t sizeofWorld;
  const char* pluginName;
  const char* pluginVersion;
  const StuntmanTypeInfo* types;
  uint32_t typeCount;
} StuntmanPluginInfo;

typedef const StuntmanPluginInfo* (*StuntmanEntryFn)(void);

#ifdef __cplusplus
}
#endif

#endif /* STUNTMAN_PLUGIN_ABI_H */
