#include "stuntman/render/offscreen_context.hpp"

#include "stuntman/error.hpp"

#include <GL/osmesa.h>
#include <dlfcn.h>

namespace stuntman::render {

namespace {

// The few OSMesa entry points, resolved once from a privately opened libOSMesa.
struct OsMesa {
  void* library = nullptr;
  std::string error;
  decltype(&::OSMesaCreateContextAttribs) createContextAttribs = nullptr;
  decltype(&::OSMesaMakeCurrent) makeCurrent = nullptr;
  decltype(&::OSMesaDestroyContext) destroyContext = nullptr;
  decltype(&::OSMesaGetProcAddress) getProcAddress = nullptr;

  OsMesa() {
    for (const char* name : {"libOSMesa.so.8", "libOSMesa.so.6", "libOSMesa.so"}) {
      library = dlopen(name, RTLD_NOW | RTLD_LOCAL);
      if (library) break;
    }
    if (!library) {
      const char* e = dlerror();
      error = std::string("cannot open libOSMesa (install libosmesa6): ") + (e ? e : "not found");
      return;
    }
    auto sym = [&](auto& fn, const char* name) {
      fn = reinterpret_cast<std::remove_reference_t<decltype(fn)>>(dlsym(library, name));
      if (!fn && error.empty()) error = std::string("libOSMesa has no ") + name;
    };
    sym(createContextAttribs, "OSMesaCreateContextAttribs");
    sym(makeCurrent, "OSMesaMakeCurrent");
    sym(destroyContext, "OSMesaDestroyContext");
    sym(getProcAddress, "OSMesaGetProcAddress");
  }
};

OsMesa& osmesa() {
  static OsMesa instance;
  return instance;
}

void* procAddress(const char* name) { return reinterpret_cast<void*>(osmesa().getProcAddress(name)); }

}  // namespace

bool OffscreenContext::available(std::string* why) {
  const OsMesa& m = osmesa();
  if (why) *why = m.error;
  return m.error.empty();
}

Renderer::GetProcAddress OffscreenContext::getProcAddress() { return &procAddress; }

OffscreenContext::OffscreenContext(int width, int height) : width_(width), height_(height) {
  OsMesa& m = osmesa();
  if (!m.error.empty()) throw Error("offscreen rendering: " + m.error);
  if (width <= 0 || height <= 0 || width > 16384 || height > 16384)
    throw Error("offscreen rendering: bad size " + std::to_string(width) + "x" + std::to_string(height));
  const int attribs[] = {OSMESA_FORMAT,
                         OSMESA_RGBA,
                         OSMESA_DEPTH_BITS,
                         24,
                         OSMESA_STENCIL_BITS,
                         0,
                         OSMESA_PROFILE,
                         OSMESA_CORE_PROFILE,
                         OSMESA_CONTEXT_MAJOR_VERSION,
                         3,
                         OSMESA_CONTEXT_MINOR_VERSION,
                         3,
                         0};
  context_ = m.createContextAttribs(attribs, nullptr);
  if (!context_) throw Error("offscreen rendering: OSMesa cannot create an OpenGL 3.3 core context");
  buffer_.resize(4 * size_t(width) * size_t(height));
  makeCurrent();
}

OffscreenContext::~OffscreenContext() {
  if (context_) osmesa().destroyContext(static_cast<OSMesaContext>(context_));
}

void OffscreenContext::makeCurrent() {
  if (!osmesa().makeCurrent(static_cast<OSMesaContext>(context_), buffer_.data(), GL_UNSIGNED_BYTE, width_, height_))
    throw Error("offscreen rendering: OSMesaMakeCurrent failed");
}

}  // namespace stuntman::render
