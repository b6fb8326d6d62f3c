// Helpers of the contact, collision, push and ball tests: worlds from scene text with the real
// plugins of the build tree, and whole-body quantities computed from the committed body states.
#pragma once

#include "stuntman/scene.hpp"

#include <catch2/catch.hpp>

#include <cstdio>
#include <string>

namespace stuntman::test {

inline const Registry& pluginRegistry() {
  static Registry r = [] {
    Registry reg;
    reg.loadFolders({STUNTMAN_PLUGIN_BUILD_DIR});
    return reg;
  }();
  return r;
}

// A world from scene text; relative model paths resolve against assets/scenes/.
inline std::unique_ptr<World> sceneWorld(const std::string& text) {
  return loadSceneText(text, STUNTMAN_SOURCE_DIR "/assets/scenes/test_scene.yaml", pluginRegistry());
}

// Formats a double exactly for scene text.
inline std::string num(double x) {
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", x);
  return b;
}

inline Vec3 comPosition(const System& s) {
  const ModelDescription& m = *s.model();
  Vec3 sum = Vec3::Zero();
  for (size_t i = 0; i < m.bodies.size(); ++i) sum += m.bodies[i].mass * s.bodies[i].toWorld(m.bodies[i].com);
  return sum / m.totalMass();
}

// Σ m_i v_com,i, N*s.
inline Vec3 linearMomentum(const System& s) {
  const ModelDescription& m = *s.model();
  Vec3 sum = Vec3::Zero();
  for (size_t i = 0; i < m.bodies.size(); ++i) {
    const BodyState& b = s.bodies[i];
    sum += m.bodies[i].mass * b.pointVelocity(b.toWorld(m.bodies[i].com));
  }
  return sum;
}

inline Vec3 comVelocity(const System& s) { return linearMomentum(s) / s.model()->totalMass(); }

}  // namespace stuntman::test
