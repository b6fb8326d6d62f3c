#include "gl_api.hpp"

namespace stuntman::render {

const char* GlApi::load(void* (*getProcAddress)(const char* name)) {
#define STUNTMAN_GL_LOAD(type, name)                                \
  name = reinterpret_cast<type>(getProcAddress("gl" #name));        \
  if (!name) return "gl" #name;
  STUNTMAN_GL_FUNCTIONS(STUNTMAN_GL_LOAD)
#undef STUNTMAN_GL_LOAD
  return nullptr;
}

}  // namespace stuntman::render
