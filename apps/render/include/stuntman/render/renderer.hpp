// The one renderer of Stuntman: OpenGL 3.3 core, drawing a World into the current framebuffer.
//
// The same code serves the GLFW window of the viewer and the OSMesa offscreen context of headless
// capture and tests: it is given the context's getProcAddress and calls only what it loaded.
//
// A frame: (1) a shadow map from one directional light, fitted around the camera target;
// (2) ground/terrain with a grid, bodies (visual shapes: glTF meshes and primitives, or the
// collision shapes), all lit by the light and a sky/ground hemisphere, receiving shadows;
// (3) overlays: support polygon, centre of mass and its ground projection, contact forces,
// pelvis facing/up vectors, joints at their limits, and lines the front end adds (a mouse push).
// World frame, y up, m. A renderer needs its context current for every call, including the
// destructor.
#pragma once

#include "stuntman/render/camera.hpp"
#include "stuntman/render/image.hpp"
#include "stuntman/render/mesh.hpp"
#include "stuntman/world.hpp"

#include <array>
#include <memory>
#include <optional>
#include <span>
#include <string>

namespace stuntman::render {

using Rgba = std::array<float, 4>;  // linear colour, 0..1

// A thick line (a thin cylinder) the front end wants drawn, e.g. the drag of a mouse push.
struct OverlayLine {
  Vec3 from = Vec3::Zero(), to = Vec3::Zero();  // world, m
  Rgba color{1.0f, 0.9f, 0.1f, 1.0f};
  double radius = 0.008;                        // m
  bool arrowHead = true;
};

struct RenderOptions {
  bool shadows = true;
  bool grid = true;
  bool collisionShapes = false;   // draw collision shapes instead of visual shapes
  bool supportPolygon = true;
  bool centerOfMass = true;
  bool contactForces = true;
  bool pelvisAxes = true;
  bool jointLimits = true;
  double forceScaleMPerN = 0.0015;          // contact force lines: metres per newton
  std::array<float, 3> background{0.64f, 0.74f, 0.85f};  // the clear colour, display (sRGB) values
  Vec3 lightDirection{-0.45, -1.0, -0.3};   // the direction the light travels, world
  const System* highlightSystem = nullptr;  // a body drawn tinted (hovered or pushed)
  int highlightBody = -1;
  std::span<const OverlayLine> extraLines;
};

class Renderer {
 public:
  using GetProcAddress = void* (*)(const char* name);
  // Loads the GL entry points and builds shaders, primitives and the shadow map. Throws
  // stuntman::Error when the context lacks an entry point or a shader does not compile.
  explicit Renderer(GetProcAddress getProcAddress);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Draws `world` into the bound framebuffer, viewport (0, 0, width, height).
  void render(const World& world, const Camera& camera, int width, int height, const RenderOptions& options = {});
  // Reads the bound framebuffer back (top row first, alpha forced opaque).
  Image readPixels(int width, int height);

  // Forget the GPU meshes built for models and geometries (call after loading another world).
  void clearCache();
  MeshCache& meshes();
  const std::string& glVersion() const;  // GL_VERSION and GL_RENDERER of the context

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// The point a camera following a character looks at: below its centre of mass (at 3/4 of its
// height, no lower than 0.4 m), so that the feet and the ground around them stay in view. The
// first character when `system` is null; nullopt when the world has none.
std::optional<Vec3> characterFocus(const World& world, const System* system = nullptr);
// A camera looking at characterFocus() from the character's right side (the default camera
// otherwise), as headless capture and the viewer start with.
Camera defaultCamera(const World& world);

}  // namespace stuntman::render
