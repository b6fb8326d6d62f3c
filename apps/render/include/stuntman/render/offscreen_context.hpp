// A headless OpenGL 3.3 core context from OSMesa (llvmpipe), for capture, tests and benchmarks.
//
// libOSMesa is opened at run time (dlopen), never linked: a process may also hold a GLX window,
// and OSMesa's own gl* symbols must not shadow libGL's. The context renders into a buffer it owns.
#pragma once

#include "stuntman/render/renderer.hpp"

#include <string>
#include <vector>

namespace stuntman::render {

class OffscreenContext {
 public:
  // Creates a width × height RGBA context with a 24-bit depth buffer and makes it current. Throws
  // stuntman::Error saying what is missing (libOSMesa.so.8, a core profile context...).
  OffscreenContext(int width, int height);
  ~OffscreenContext();
  OffscreenContext(const OffscreenContext&) = delete;
  OffscreenContext& operator=(const OffscreenContext&) = delete;

  void makeCurrent();
  int width() const { return width_; }
  int height() const { return height_; }
  // OSMesaGetProcAddress, for Renderer.
  static Renderer::GetProcAddress getProcAddress();
  // True if libOSMesa can be opened here; `why` gets the reason when not.
  static bool available(std::string* why = nullptr);

 private:
  void* context_ = nullptr;
  int width_ = 0, height_ = 0;
  std::vector<unsigned char> buffer_;
};

}  // namespace stuntman::render
