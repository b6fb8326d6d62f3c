// The renderer: shadow pass, lit pass, overlays. See renderer.hpp for the frame's outline.
#include "stuntman/render/renderer.hpp"

#include "gl_api.hpp"
#include "stuntman/error.hpp"
#include "stuntman/render/overlays.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <vector>

namespace stuntman::render {

namespace {

constexpr int kShadowMapSize = 2048;
const Rgba kDefaultBodyColor{0.82f, 0.42f, 0.18f, 1.0f};
const Rgba kGroundColor{0.56f, 0.56f, 0.53f, 1.0f};
const Rgba kComColor{0.95f, 0.15f, 0.75f, 1.0f};
const Rgba kSupportColor{0.1f, 0.75f, 0.25f, 0.45f};
const Rgba kForceColor{1.0f, 0.85f, 0.05f, 1.0f};
const Rgba kSlidingColor{1.0f, 0.35f, 0.05f, 1.0f};
const Rgba kFacingColor{0.9f, 0.1f, 0.1f, 1.0f};
const Rgba kUpColor{0.1f, 0.35f, 0.95f, 1.0f};
const Rgba kLimitColor{1.0f, 0.05f, 0.05f, 1.0f};

const char* kLitVertex = R"(#version 330 core
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
uniform mat4 uModel;
uniform mat3 uNormalMatrix;
uniform mat4 uViewProj;
uniform mat4 uLightViewProj;
out vec3 vWorld;
out vec3 vNormal;
out vec4 vLight;
void main() {
  vec4 world = uModel * vec4(aPosition, 1.0);
  vWorld = world.xyz;
  vNormal = uNormalMatrix * aNormal;
  vLight = uLightViewProj * world;
  gl_Position = uViewProj * world;
}
)";

// Lighting in linear space: a key light with a percentage-closer filtered shadow, a sky/ground hemisphere, then gamma
// 2.2 and a distance fog toward the clear colour (so the ground has no visible edge).
const char* kLitFragment = R"(#version 330 core
in vec3 vWorld;
in vec3 vNormal;
in vec4 vLight;
uniform vec4 uColor;
uniform vec3 uToLight;
uniform vec3 uEye;
uniform vec3 uBackground;
uniform sampler2DShadow uShadowMap;
uniform float uShadowTexel;
uniform int uShadows;
uniform int uGrid;
uniform float uUnlit;
out vec4 fragColor;

float lit() {
  vec3 p = vLight.xyz / vLight.w * 0.5 + 0.5;
  if (p.z >= 1.0 || p.x <= 0.0 || p.y <= 0.0 || p.x >= 1.0 || p.y >= 1.0) return 1.0;
  float s = 0.0;
  // Four taps half a texel apart, each a bilinear 2x2 comparison: a 3x3-texel soft edge.
  for (int i = 0; i < 4; ++i) {
    vec2 o = (vec2(i & 1, i >> 1) - 0.5) * uShadowTexel;
    s += texture(uShadowMap, vec3(p.xy + o, p.z - 0.0008));
  }
  return s * 0.25;
}

void main() {
  vec3 n = normalize(vNormal);
  if (!gl_FrontFacing) n = -n;
  vec3 base = uColor.rgb;
  if (uGrid == 1) {
    // Half-metre checker tiles, thin lines every metre (anti-aliased by the screen derivative).
    vec2 xz = vWorld.xz;
    float checker = mod(floor(xz.x * 2.0) + floor(xz.y * 2.0), 2.0);
    base *= mix(0.92, 1.04, checker);
    vec2 g = abs(fract(xz - 0.5) - 0.5) / max(fwidth(xz), vec2(1e-4));
    float line = 1.0 - min(min(g.x, g.y), 1.0);
    base = mix(base, vec3(0.2, 0.2, 0.22), 0.6 * line);
  }
  float diffuse = max(dot(n, uToLight), 0.0);
  float shadow = uShadows == 1 ? lit() : 1.0;
  vec3 hemisphere = mix(vec3(0.30, 0.27, 0.24), vec3(0.55, 0.62, 0.75), 0.5 + 0.5 * n.y);
  vec3 c = base * (0.55 * hemisphere + vec3(1.0, 0.96, 0.88) * 0.85 * diffuse * shadow);
  c = mix(c, base, uUnlit);
  c = pow(clamp(c, 0.0, 1.0), vec3(1.0 / 2.2));
  float d = length(vWorld - uEye);
  c = mix(c, uBackground, 1.0 - exp(-max(d - 20.0, 0.0) * 0.05));
  fragColor = vec4(c, uColor.a);
}
)";

const char* kDepthVertex = R"(#version 330 core
layout(location = 0) in vec3 aPosition;
uniform mat4 uModel;
uniform mat4 uLightViewProj;
void main() { gl_Position = uLightViewProj * uModel * vec4(aPosition, 1.0); }
)";

const char* kDepthFragment = R"(#version 330 core
void main() {}
)";

using Mat4 = Eigen::Matrix4f;

Mat4 poseMatrix(const Mat3& R, const Vec3& p) {
  Mat4 M = Mat4::Identity();
  M.block<3, 3>(0, 0) = R.cast<float>();
  M.block<3, 1>(0, 3) = p.cast<float>();
  return M;
}

// A rotation taking +y to the unit vector `d`.
Mat3 rotationYTo(const Vec3& d) {
  return Eigen::Quaterniond::FromTwoVectors(Vec3::UnitY(), d).toRotationMatrix();
}

Mat4 lookAt(const Vec3& eye, const Vec3& target, const Vec3& up) {
  const Vec3 f = (target - eye).normalized();
  const Vec3 s = f.cross(up).normalized();
  const Vec3 u = s.cross(f);
  Eigen::Matrix4d V = Eigen::Matrix4d::Identity();
  V.block<1, 3>(0, 0) = s.transpose();
  V.block<1, 3>(1, 0) = u.transpose();
  V.block<1, 3>(2, 0) = -f.transpose();
  V(0, 3) = -s.dot(eye);
  V(1, 3) = -u.dot(eye);
  V(2, 3) = f.dot(eye);
  return V.cast<float>();
}

Mat4 ortho(double halfWidth, double nearPlane, double farPlane) {
  Mat4 P = Mat4::Identity();
  P(0, 0) = float(1.0 / halfWidth);
  P(1, 1) = float(1.0 / halfWidth);
  P(2, 2) = float(-2.0 / (farPlane - nearPlane));
  P(2, 3) = float(-(farPlane + nearPlane) / (farPlane - nearPlane));
  return P;
}

}  // namespace

struct GpuMesh {
  GLuint vao = 0, vbo = 0, ebo = 0;
  GLsizei count = 0;
  Rgba color{1, 1, 1, 1};
  bool flat = false;    // a horizontal surface (a ground plane): drawn as the 400 m ground at its
  float height = 0.0f;  // height, so its edge never shows, and casting no shadow
};

struct Renderer::Impl {
  GlApi gl;
  std::string version;
  GLuint lit = 0, depth = 0;
  GLuint shadowFbo = 0, shadowTexture = 0;
  GpuMesh sphere, cylinder, cone, disc, ground;
  GpuMesh dynamicMesh;  // re-filled every frame: support polygons
  MeshCache meshes;
  // Per model (and shape set), per body, its meshes in the body frame.
  std::map<std::pair<const ModelDescription*, bool>, std::vector<std::vector<GpuMesh>>> bodyMeshes;
  std::map<const Geometry*, std::vector<GpuMesh>> geometryMeshes;
  // Locations in the lit program.
  GLint uModel = -1, uNormalMatrix = -1, uViewProj = -1, uLightViewProj = -1, uColor = -1, uToLight = -1, uEye = -1,
        uBackground = -1, uShadowMap = -1, uShadowTexel = -1, uShadows = -1, uGrid = -1, uUnlit = -1;
  GLint dModel = -1, dLightViewProj = -1;
  bool depthPass = false;  // draw() writes depth from the light only

  GLuint compile(const char* vertex, const char* fragment, const char* name) {
    auto stage = [&](GLenum type, const char* source) {
      const GLuint s = gl.CreateShader(type);
      gl.ShaderSource(s, 1, &source, nullptr);
      gl.CompileShader(s);
      GLint ok = 0;
      gl.GetShaderiv(s, GL_COMPILE_STATUS, &ok);
      if (!ok) {
        char log[2048] = {};
        gl.GetShaderInfoLog(s, sizeof log, nullptr, log);
        throw Error(std::string("renderer: the ") + name + " shader does not compile: " + log);
      }
      return s;
    };
    const GLuint vs = stage(GL_VERTEX_SHADER, vertex), fs = stage(GL_FRAGMENT_SHADER, fragment);
    const GLuint p = gl.CreateProgram();
    gl.AttachShader(p, vs);
    gl.AttachShader(p, fs);
    gl.LinkProgram(p);
    gl.DeleteShader(vs);
    gl.DeleteShader(fs);
    GLint ok = 0;
    gl.GetProgramiv(p, GL_LINK_STATUS, &ok);
    if (!ok) {
      char log[2048] = {};
      gl.GetProgramInfoLog(p, sizeof log, nullptr, log);
      throw Error(std::string("renderer: the ") + name + " program does not link: " + log);
    }
    return p;
  }

  void upload(GpuMesh& g, const TriMesh& m, GLenum usage = GL_STATIC_DRAW) {
    if (!g.vao) {
      gl.GenVertexArrays(1, &g.vao);
      gl.GenBuffers(1, &g.vbo);
      gl.GenBuffers(1, &g.ebo);
    }
    // Interleaved position + normal.
    std::vector<float> interleaved(6 * m.vertexCount());
    for (size_t i = 0; i < m.vertexCount(); ++i)
      for (size_t k = 0; k < 3; ++k) {
        interleaved[6 * i + k] = m.positions[3 * i + k];
        interleaved[6 * i + 3 + k] = m.normals[3 * i + k];
      }
    gl.BindVertexArray(g.vao);
    gl.BindBuffer(GL_ARRAY_BUFFER, g.vbo);
    gl.BufferData(GL_ARRAY_BUFFER, GLsizeiptr(interleaved.size() * sizeof(float)), interleaved.data(), usage);
    gl.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, g.ebo);
    gl.BufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(m.indices.size() * sizeof(uint32_t)), m.indices.data(), usage);
    gl.VertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), nullptr);
    gl.EnableVertexAttribArray(0);
    gl.VertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), reinterpret_cast<void*>(3 * sizeof(float)));
    gl.EnableVertexAttribArray(1);
    gl.BindVertexArray(0);
    g.count = GLsizei(m.indices.size());
    g.color = m.color;
  }

  GpuMesh make(const TriMesh& m) {
    GpuMesh g;
    upload(g, m);
    return g;
  }

  void release(GpuMesh& g) {
    if (!g.vao) return;
    gl.DeleteVertexArrays(1, &g.vao);
    gl.DeleteBuffers(1, &g.vbo);
    gl.DeleteBuffers(1, &g.ebo);
    g = GpuMesh{};
  }

  // One draw of `mesh` with model matrix M (normals by its inverse transpose) and a colour.
  void draw(const GpuMesh& mesh, const Mat4& M, const Rgba& color, float unlit = 0.0f) {
    if (!mesh.count) return;
    if (depthPass) {
      gl.UniformMatrix4fv(dModel, 1, GL_FALSE, M.data());
    } else {
      const Eigen::Matrix3f N = M.block<3, 3>(0, 0).inverse().transpose();
      gl.UniformMatrix4fv(uModel, 1, GL_FALSE, M.data());
      gl.UniformMatrix3fv(uNormalMatrix, 1, GL_FALSE, N.data());
      gl.Uniform4fv(uColor, 1, color.data());
      gl.Uniform1f(uUnlit, unlit);
    }
    gl.BindVertexArray(mesh.vao);
    gl.DrawElements(GL_TRIANGLES, mesh.count, GL_UNSIGNED_INT, nullptr);
  }

  // A cylinder from a to b (with a cone at b when `head`).
  void segment(const Vec3& a, const Vec3& b, double radius, const Rgba& color, bool head, float unlit = 0.3f) {
    const Vec3 d = b - a;
    const double len = d.norm();
    if (len < 1e-6) return;
    const Mat3 R = rotationYTo(d / len);
    const double headLength = head ? std::min(0.35 * len, 6 * radius) : 0.0;
    Mat4 M = poseMatrix(R, a);
    M.block<3, 3>(0, 0) = (R * Vec3(radius, len - headLength, radius).asDiagonal()).cast<float>();
    draw(cylinder, M, color, unlit);
    if (head) {
      Mat4 H = poseMatrix(R, a + d * ((len - headLength) / len));
      H.block<3, 3>(0, 0) = (R * Vec3(2.5 * radius, headLength, 2.5 * radius).asDiagonal()).cast<float>();
      draw(cone, H, color, unlit);
    }
  }

  void marker(const Vec3& p, double radius, const Rgba& color, float unlit = 0.3f) {
    Mat4 M = Mat4::Identity();
    M.block<3, 3>(0, 0) *= float(radius);
    M.block<3, 1>(0, 3) = p.cast<float>();
    draw(sphere, M, color, unlit);
  }

  std::vector<std::vector<GpuMesh>>& meshesOf(const ModelDescription& model, bool collision) {
    auto key = std::make_pair(&model, collision);
    auto it = bodyMeshes.find(key);
    if (it != bodyMeshes.end() && it->second.size() == model.bodies.size()) return it->second;
    if (it != bodyMeshes.end()) {
      for (auto& body : it->second)
        for (auto& g : body) release(g);
      bodyMeshes.erase(it);
    }
    std::vector<std::vector<GpuMesh>> out(model.bodies.size());
    for (size_t b = 0; b < model.bodies.size(); ++b) {
      const BodyDescription& body = model.bodies[b];
      const auto& shapes = collision || body.visual.empty() ? body.collision : body.visual;
      for (const ShapeDescription& s : shapes) {
        TriMesh m;
        try {
          m = meshes.shape(s, model.sourceFile);
        } catch (const std::exception&) {
          continue;  // an unreadable mesh file: the body shows its other shapes
        }
        if (s.type != ShapeType::Mesh || collision) m.color = kDefaultBodyColor;
        out[b].push_back(make(m));
      }
    }
    return bodyMeshes.emplace(key, std::move(out)).first->second;
  }

  std::vector<GpuMesh>& meshesOf(const Geometry& g) {
    auto it = geometryMeshes.find(&g);
    if (it != geometryMeshes.end()) return it->second;
    std::vector<GpuMesh> out;
    std::vector<Vec3> vertices;
    std::vector<int> indices;
    g.triangulate(vertices, indices);
    if (!vertices.empty() && indices.size() >= 3) {
      // Flat-shaded: one vertex per corner, so terrain facets read clearly.
      TriMesh m;
      m.color = kGroundColor;
      for (size_t t = 0; t + 2 < indices.size(); t += 3) {
        const Vec3 a = vertices.at(size_t(indices[t])), b = vertices.at(size_t(indices[t + 1])),
                   c = vertices.at(size_t(indices[t + 2]));
        Vec3 n = (b - a).cross(c - a);
        if (n.norm() < 1e-12) continue;
        n.normalize();
        for (const Vec3* p : {&a, &b, &c}) {
          m.positions.insert(m.positions.end(), {float(p->x()), float(p->y()), float(p->z())});
          m.normals.insert(m.normals.end(), {float(n.x()), float(n.y()), float(n.z())});
          m.indices.push_back(uint32_t(m.indices.size()));
        }
      }
      GpuMesh gpu = make(m);
      float lo = 1e30f, hi = -1e30f;
      for (size_t i = 1; i < m.positions.size(); i += 3) {
        lo = std::min(lo, m.positions[i]);
        hi = std::max(hi, m.positions[i]);
      }
      gpu.flat = hi - lo < 0.01f;
      gpu.height = 0.5f * (lo + hi);
      out.push_back(gpu);
    }
    return geometryMeshes.emplace(&g, std::move(out)).first->second;
  }

  // Everything that casts and receives shadows: ground, terrain and bodies.
  void drawScene(const World& world, const RenderOptions& o) {
    bool anyTerrain = false;
    for (const auto& g : world.geometries())
      for (const GpuMesh& m : meshesOf(*g)) {
        anyTerrain = true;
        if (depthPass && m.flat) continue;
        if (!depthPass) gl.Uniform1i(uGrid, o.grid ? 1 : 0);
        if (m.flat) {
          Mat4 M = Mat4::Identity();
          M(1, 3) = m.height;
          draw(ground, M, m.color);
        } else {
          draw(m, Mat4::Identity(), m.color);
        }
      }
    if (!anyTerrain && !depthPass) {
      // No geometry with a mesh: a large plane at the ground height below the origin.
      gl.Uniform1i(uGrid, o.grid ? 1 : 0);
      Mat4 M = Mat4::Identity();
      M(1, 3) = float(groundHeightBelow(world, Vec3(0, 1, 0)));
      draw(ground, M, kGroundColor);
    }
    if (!depthPass) gl.Uniform1i(uGrid, 0);
    for (const auto& sys : world.systems()) {
      const ModelDescription* model = sys->model();
      if (!model || sys->bodies.size() != model->bodies.size()) continue;
      auto& perBody = meshesOf(*model, o.collisionShapes);
      for (size_t b = 0; b < perBody.size(); ++b) {
        const Mat4 M = poseMatrix(sys->bodies[b].R, sys->bodies[b].p);
        const bool highlight = sys.get() == o.highlightSystem && int(b) == o.highlightBody;
        for (const GpuMesh& m : perBody[b]) {
          Rgba c = m.color;
          if (highlight) c = {std::min(1.0f, c[0] * 0.6f + 0.4f), std::min(1.0f, c[1] * 0.6f + 0.4f), c[2] * 0.5f, c[3]};
          draw(m, M, c);
        }
      }
    }
  }

  void drawOverlays(const World& world, const RenderOptions& o) {
    const SceneOverlay ov = computeOverlay(world);
    // Support polygons: translucent fans just above the ground, no depth writes.
    if (o.supportPolygon) {
      TriMesh fan;
      for (const CharacterOverlay& ch : ov.characters) {
        if (ch.supportPolygon.size() < 3) continue;
        const uint32_t base = uint32_t(fan.vertexCount());
        for (const Vec3& p : ch.supportPolygon) {
          fan.positions.insert(fan.positions.end(), {float(p.x()), float(p.y() + 0.004), float(p.z())});
          fan.normals.insert(fan.normals.end(), {0.0f, 1.0f, 0.0f});
        }
        for (uint32_t i = 1; i + 1 < ch.supportPolygon.size(); ++i) fan.indices.insert(fan.indices.end(), {base, base + i, base + i + 1});
      }
      if (!fan.indices.empty()) {
        upload(dynamicMesh, fan, GL_STREAM_DRAW);
        gl.Enable(GL_BLEND);
        gl.DepthMask(GL_FALSE);
        draw(dynamicMesh, Mat4::Identity(), kSupportColor, 0.6f);
        gl.DepthMask(GL_TRUE);
        gl.Disable(GL_BLEND);
      }
      for (const CharacterOverlay& ch : ov.characters) {
        const auto& poly = ch.supportPolygon;
        for (size_t i = 0; i < poly.size() && poly.size() >= 2; ++i) {
          const Vec3 lift(0, 0.005, 0);
          segment(poly[i] + lift, poly[(i + 1) % poly.size()] + lift, 0.006, kSupportColor, false, 0.5f);
        }
      }
    }
    if (o.contactForces)
      for (const ContactForce& c : ov.contacts) {
        segment(c.point, c.point + o.forceScaleMPerN * c.force, 0.011, c.sliding ? kSlidingColor : kForceColor, true);
        marker(c.point, 0.016, c.sliding ? kSlidingColor : kForceColor);
      }
    for (const CharacterOverlay& ch : ov.characters) {
      if (o.centerOfMass) {
        segment(ch.com, ch.comGround, 0.003, kComColor, false, 0.5f);
        Mat4 D = Mat4::Identity();
        D.block<3, 1>(0, 3) = (ch.comGround + Vec3(0, 0.006, 0)).cast<float>();
        draw(disc, D, kComColor, 0.5f);
      }
    }
    // Markers inside the body (COM, pelvis axes, joint limits) stay visible: no depth test.
    gl.Disable(GL_DEPTH_TEST);
    for (const CharacterOverlay& ch : ov.characters) {
      if (o.centerOfMass) marker(ch.com, 0.03, kComColor, 0.5f);
      if (o.pelvisAxes) {
        segment(ch.pelvisOrigin, ch.pelvisOrigin + 0.4 * ch.facing, 0.008, kFacingColor, true);
        segment(ch.pelvisOrigin, ch.pelvisOrigin + 0.4 * ch.up, 0.008, kUpColor, true);
      }
    }
    if (o.jointLimits)
      for (const JointAtLimit& j : ov.jointsAtLimits) marker(j.position, 0.035, kLimitColor, 0.5f);
    gl.Enable(GL_DEPTH_TEST);
    for (const OverlayLine& l : o.extraLines) segment(l.from, l.to, l.radius, l.color, l.arrowHead, 0.4f);
  }
};

Renderer::Renderer(GetProcAddress getProcAddress) : impl_(std::make_unique<Impl>()) {
  Impl& r = *impl_;
  if (const char* missing = r.gl.load(getProcAddress))
    throw Error(std::string("renderer: the OpenGL context lacks ") + missing + " (OpenGL 3.3 core is needed)");
  auto str = [&](GLenum e) {
    const GLubyte* s = r.gl.GetString(e);
    return s ? std::string(reinterpret_cast<const char*>(s)) : std::string("?");
  };
  r.version = str(GL_VERSION) + " (" + str(GL_RENDERER) + ")";
  r.lit = r.compile(kLitVertex, kLitFragment, "lit");
  r.depth = r.compile(kDepthVertex, kDepthFragment, "shadow depth");
  auto loc = [&](GLuint p, const char* n) { return r.gl.GetUniformLocation(p, n); };
  r.uModel = loc(r.lit, "uModel");
  r.uNormalMatrix = loc(r.lit, "uNormalMatrix");
  r.uViewProj = loc(r.lit, "uViewProj");
  r.uLightViewProj = loc(r.lit, "uLightViewProj");
  r.uColor = loc(r.lit, "uColor");
  r.uToLight = loc(r.lit, "uToLight");
  r.uEye = loc(r.lit, "uEye");
  r.uBackground = loc(r.lit, "uBackground");
  r.uShadowMap = loc(r.lit, "uShadowMap");
  r.uShadowTexel = loc(r.lit, "uShadowTexel");
  r.uShadows = loc(r.lit, "uShadows");
  r.uGrid = loc(r.lit, "uGrid");
  r.uUnlit = loc(r.lit, "uUnlit");
  r.dModel = loc(r.depth, "uModel");
  r.dLightViewProj = loc(r.depth, "uLightViewProj");

  // Unit primitives for overlays; the ground is a 400 m square at y = 0.
  r.sphere = r.make(makeSphere(1.0, 16, 8));
  r.cylinder = r.make(makeCylinder(1.0, 1.0, 10));
  r.cone = r.make(makeCone(1.0, 1.0, 12));
  {
    TriMesh disc = makeCylinder(0.06, 0.002, 24);
    r.disc = r.make(disc);
    // One upward quad (a box would shade every ground pixel twice, its bottom face first).
    TriMesh ground;
    for (const auto& [x, z] : {std::pair{-200.0f, -200.0f}, {200.0f, -200.0f}, {200.0f, 200.0f}, {-200.0f, 200.0f}}) {
      ground.positions.insert(ground.positions.end(), {x, 0.0f, z});
      ground.normals.insert(ground.normals.end(), {0.0f, 1.0f, 0.0f});
    }
    ground.indices = {0, 2, 1, 0, 3, 2};
    r.ground = r.make(ground);
  }

  // The shadow map: a depth texture compared in the shader (sampler2DShadow).
  r.gl.GenTextures(1, &r.shadowTexture);
  r.gl.BindTexture(GL_TEXTURE_2D, r.shadowTexture);
  r.gl.TexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT24, kShadowMapSize, kShadowMapSize, 0, GL_DEPTH_COMPONENT,
                  GL_FLOAT, nullptr);
  r.gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  r.gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  r.gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  r.gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  r.gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
  r.gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
  r.gl.GenFramebuffers(1, &r.shadowFbo);
  r.gl.BindFramebuffer(GL_FRAMEBUFFER, r.shadowFbo);
  r.gl.FramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, r.shadowTexture, 0);
  r.gl.DrawBuffer(GL_NONE);
  r.gl.ReadBuffer(GL_NONE);
  const GLenum status = r.gl.CheckFramebufferStatus(GL_FRAMEBUFFER);
  r.gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
  if (status != GL_FRAMEBUFFER_COMPLETE) throw Error("renderer: the shadow-map framebuffer is incomplete");
}

Renderer::~Renderer() {
  Impl& r = *impl_;
  clearCache();
  for (GpuMesh* g : {&r.sphere, &r.cylinder, &r.cone, &r.disc, &r.ground, &r.dynamicMesh}) r.release(*g);
  r.gl.DeleteFramebuffers(1, &r.shadowFbo);
  r.gl.DeleteTextures(1, &r.shadowTexture);
  r.gl.DeleteProgram(r.lit);
  r.gl.DeleteProgram(r.depth);
}

void Renderer::clearCache() {
  Impl& r = *impl_;
  for (auto& [key, bodies] : r.bodyMeshes)
    for (auto& body : bodies)
      for (auto& g : body) r.release(g);
  r.bodyMeshes.clear();
  for (auto& [key, list] : r.geometryMeshes)
    for (auto& g : list) r.release(g);
  r.geometryMeshes.clear();
}

MeshCache& Renderer::meshes() { return impl_->meshes; }
const std::string& Renderer::glVersion() const { return impl_->version; }

void Renderer::render(const World& world, const Camera& camera, int width, int height, const RenderOptions& o) {
  Impl& r = *impl_;
  GlApi& gl = r.gl;
  if (width <= 0 || height <= 0) return;
  GLint framebuffer = 0;
  gl.GetIntegerv(GL_FRAMEBUFFER_BINDING, &framebuffer);

  // The light's view: an orthographic box around the camera target, wide enough for what is seen.
  const Vec3 toLight = -o.lightDirection.normalized();
  const double half = std::clamp(camera.distance * 0.9, 3.0, 40.0);
  const Vec3 focus = camera.target;
  const Mat4 lightViewProj = ortho(half, 0.1, 4 * half + 40) * lookAt(focus + toLight * (2 * half + 20), focus,
                                                                      std::abs(toLight.y()) > 0.99 ? Vec3::UnitZ() : Vec3::UnitY());

  gl.Enable(GL_DEPTH_TEST);
  gl.DepthFunc(GL_LEQUAL);
  gl.Disable(GL_CULL_FACE);
  gl.Disable(GL_BLEND);
  gl.BlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);

  // (1) Shadow pass.
  if (o.shadows) {
    gl.BindFramebuffer(GL_FRAMEBUFFER, r.shadowFbo);
    gl.Viewport(0, 0, kShadowMapSize, kShadowMapSize);
    gl.Clear(GL_DEPTH_BUFFER_BIT);
    gl.Enable(GL_POLYGON_OFFSET_FILL);
    gl.PolygonOffset(2.0f, 4.0f);
    gl.UseProgram(r.depth);
    gl.UniformMatrix4fv(r.dLightViewProj, 1, GL_FALSE, lightViewProj.data());
    r.depthPass = true;
    r.drawScene(world, o);
    r.depthPass = false;
    gl.Disable(GL_POLYGON_OFFSET_FILL);
    gl.BindFramebuffer(GL_FRAMEBUFFER, GLuint(framebuffer));
  }

  // (2) Lit pass.
  gl.Viewport(0, 0, width, height);
  gl.ClearColor(o.background[0], o.background[1], o.background[2], 1.0f);
  gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  gl.UseProgram(r.lit);
  const Mat4 viewProj = camera.projection(double(width) / double(height)) * camera.view();
  const Eigen::Vector3f eye = camera.eye().cast<float>(), light = toLight.cast<float>();
  gl.UniformMatrix4fv(r.uViewProj, 1, GL_FALSE, viewProj.data());
  gl.UniformMatrix4fv(r.uLightViewProj, 1, GL_FALSE, lightViewProj.data());
  gl.Uniform3fv(r.uToLight, 1, light.data());
  gl.Uniform3fv(r.uEye, 1, eye.data());
  gl.Uniform3fv(r.uBackground, 1, o.background.data());
  gl.ActiveTexture(GL_TEXTURE0);
  gl.BindTexture(GL_TEXTURE_2D, r.shadowTexture);
  gl.Uniform1i(r.uShadowMap, 0);
  gl.Uniform1f(r.uShadowTexel, 1.0f / kShadowMapSize);
  gl.Uniform1i(r.uShadows, o.shadows ? 1 : 0);
  gl.Uniform1i(r.uGrid, 0);
  r.drawScene(world, o);

  // (3) Overlays: no shadows on them.
  gl.Uniform1i(r.uShadows, 0);
  r.drawOverlays(world, o);
  gl.BindVertexArray(0);
  gl.UseProgram(0);
}

Image Renderer::readPixels(int width, int height) {
  GlApi& gl = impl_->gl;
  Image img;
  img.width = width;
  img.height = height;
  img.rgba.resize(4 * size_t(width) * size_t(height));
  gl.Finish();
  gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
  gl.ReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, img.rgba.data());
  img.flipVertically();
  for (size_t i = 3; i < img.rgba.size(); i += 4) img.rgba[i] = 255;
  return img;
}

std::optional<Vec3> characterFocus(const World& world, const System* system) {
  for (const CharacterOverlay& ch : computeOverlay(world).characters)
    if (!system || ch.system == system) return Vec3(ch.com.x(), std::max(0.4, 0.75 * ch.com.y()), ch.com.z());
  return std::nullopt;
}

Camera defaultCamera(const World& world) {
  Camera c;
  if (const auto focus = characterFocus(world)) {
    c.target = *focus;
    c.distance = 3.6;
  }
  return c;
}

}  // namespace stuntman::render
