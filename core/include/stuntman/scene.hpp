// Scene files (YAML): world settings, systems, simulators, actuators, geometries, a timeline.
//
//   world: {timestep: 0.0005, control_step: 0.005, duration: 10, gravity: [0, -9.81, 0], seed: 1}
//   plugin_path: [my_plugins]            # optional, relative to the scene file
//   systems:    [{name: robot, type: articulated, model: ../models/robot.yaml}]
//   geometries: [{name: floor, type: plane}]
//   simulators: [{name: sim, type: featherstone, systems: [robot], integrator: rk4}]
//   actuators:  [{name: contact, type: ground_contact, systems: [robot], friction: 0.6}]
//   timeline:   [{at: 2.0, do: "sit"}]
//
// Every key is checked: unknown keys get a "did you mean", every parameter is checked against its
// type's declaration, and each error names the file, line, column and key path.
#pragma once

#include "stuntman/plugin_loader.hpp"
#include "stuntman/world.hpp"

#include <memory>
#include <string>

namespace stuntman {

struct SceneOptions {
  bool overrideDuration = false;
  double duration = 0.0;
  bool overrideSeed = false;
  uint64_t seed = 0;
};

// Loads the plugins a scene can see (its own folders first) into `registry`.
void loadScenePlugins(Registry& registry, const std::string& sceneFile);

// Builds a world from a scene file: creates and configures every object, resolves names, and
// initialises the world. Throws SceneError / PluginError with the location.
std::unique_ptr<World> loadScene(const std::string& sceneFile, const Registry& registry,
                                 const SceneOptions& options = {});
std::unique_ptr<World> loadSceneText(const std::string& text, const std::string& fileName,
                                     const Registry& registry, const SceneOptions& options = {});

}  // namespace stuntman
