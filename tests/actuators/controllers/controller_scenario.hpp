// Helpers of the controller scenario tests: a demo scene of assets/scenes/ loaded with the real
// plugins of the build tree, run headless, and its supervisor's transition log read back. A
// scenario passes by its outcome (STYLE.md): the controller wins a bid from the user's initial
// condition and reaches its post-conditions within its time limit.
#pragma once

#include "stuntman/scene.hpp"
#include "stuntman/world.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace stuntman::test {

inline const Registry& controllerRegistry() {
  static Registry r = [] {
    Registry reg;
    reg.loadFolders({STUNTMAN_PLUGIN_BUILD_DIR});
    return reg;
  }();
  return r;
}

// One supervisor transition: "from -> to: reason" at `time`.
struct Transition {
  double time = 0.0;
  std::string from, to, reason;
};

inline std::vector<Transition> transitions(const World& world) {
  std::vector<Transition> out;
  for (const LogEntry& e : world.logEntries()) {
    if (e.category != "transition") continue;
    const size_t arrow = e.text.find(" -> "), colon = e.text.find(": ", arrow == std::string::npos ? 0 : arrow);
    if (arrow == std::string::npos || colon == std::string::npos) continue;
    out.push_back({e.time, e.text.substr(0, arrow), e.text.substr(arrow + 4, colon - arrow - 4), e.text.substr(colon + 2)});
  }
  return out;
}

// The time of the first log line of `category` whose text contains `needle`, or -1.
inline double firstLog(const World& world, const std::string& category, const std::string& needle) {
  for (const LogEntry& e : world.logEntries())
    if (e.category == category && e.text.find(needle) != std::string::npos) return e.time;
  return -1.0;
}

// The first ground contact of the hands (any body whose name starts with `hands`: "hand" for the
// skeleton, "forearm" for the robot, whose forearms carry its hands) and of the head, s; -1: none.
struct FirstTouch {
  double hands = -1.0, head = -1.0;
};

// Runs `world` to its duration, watching for the first touches of the hands and the head.
inline FirstTouch runWatchingTouches(World& world, const std::string& hands) {
  FirstTouch first;
  while (world.time() < world.settings().duration) {
    if (world.step() != StepStatus::Ok) FAIL("the simulation failed at t = " << world.time() << " s");
    for (const ContactRecord& c : world.contacts()) {
      if (c.system == nullptr || c.system->model() == nullptr || c.body < 0) continue;
      const std::string& body = c.system->model()->bodies[static_cast<size_t>(c.body)].name;
      if (body.rfind(hands, 0) == 0 && first.hands < 0) first.hands = world.time();
      if (body == "head" && first.head < 0) first.head = world.time();
    }
  }
  return first;
}

// The rest check of issue 16 §1, sampled step by step: over the contact points of the world's
// first system, the fastest (its body and the time) and the lowest seen so far.
struct ContactPointExtremes {
  double fastest = 0.0, lowest = 1e9, at = 0.0;
  std::string body;
  void sample(const World& world) {
    const System& s = *world.systems()[0];
    const ModelDescription& m = *s.model();
    for (size_t b = 0; b < m.bodies.size(); ++b)
      for (const ContactPointDescription& cp : m.bodies[b].contactPoints) {
        const Vec3 p = s.bodies[b].toWorld(cp.position);
        lowest = std::min(lowest, p.y());
        const double speed = s.bodies[b].pointVelocity(p).norm();
        if (speed > fastest) fastest = speed, at = world.time(), body = m.bodies[b].name;
      }
  }
};

// Loads assets/scenes/<scene> and runs it for its duration.
inline std::unique_ptr<World> runScene(const std::string& scene) {
  auto world = loadScene(STUNTMAN_SOURCE_DIR "/assets/scenes/" + scene, controllerRegistry());
  REQUIRE(world->runUntil(world->settings().duration) == StepStatus::Ok);
  return world;
}

// The text of assets/scenes/<scene>, to be edited and loaded with loadSceneText.
inline std::string sceneText(const std::string& scene) {
  std::ifstream in(STUNTMAN_SOURCE_DIR "/assets/scenes/" + scene);
  REQUIRE(in.good());
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// `text` with the first `from` replaced by `to`; `from` must be there (the scene changed else).
inline std::string& replaceOnce(std::string& text, const std::string& from, const std::string& to) {
  const size_t at = text.find(from);
  REQUIRE(at != std::string::npos);
  return text.replace(at, from.size(), to);
}

// The supervisor's transitions and phases, one a line, for INFO() (shown when a check fails).
inline std::string describe(const World& world) {
  std::string text;
  for (const LogEntry& e : world.logEntries())
    if (e.category == "transition" || e.category == "phase" || e.category == "status")
      text += std::to_string(e.time) + " s " + e.category + ": " + e.text + "\n";
  return text;
}

// Activation time of `controller` (first transition to it), or -1.
inline double activated(const World& world, const std::string& controller) {
  for (const Transition& t : transitions(world))
    if (t.to == controller) return t.time;
  return -1.0;
}

// Time at which `controller` succeeded (its post-conditions ended it, or it holds them), or -1.
inline double succeeded(const World& world, const std::string& controller) {
  const double held = std::max(firstLog(world, "transition", controller + " reached its post-conditions"),
                               firstLog(world, "status", controller + " reached its post-conditions"));
  const double ended = firstLog(world, "transition", controller + " succeeded");
  if (held < 0) return ended;
  if (ended < 0) return held;
  return std::min(held, ended);
}

}  // namespace stuntman::test
