// A System without dynamics that holds a character model in a pose: the standing pose, or joint
// angles set by hand. It lets the renderer, the viewer (`--model FILE`) and the exporters show and
// test a model while no simulator is involved. Created in-process, not from a plugin.
//
// Coordinates: q has the model's position layout (model.positionCount(), joints in order) but
// means "offset from the standing pose": a revolute/prismatic/rot2/rot3 joint's angles; a planar
// root's (x, y, angle); a free root's translation (3) then a unit quaternion (x, y, z, w); a ball
// joint's quaternion (x, y, z, w). q = 0 (with w = 1) is the standing pose.
#pragma once

#include "stuntman/object.hpp"

#include <memory>
#include <string>

namespace stuntman {
class World;
}

namespace stuntman::render {

class PoseSystem : public System {
 public:
  explicit PoseSystem(ModelDescription model);
  const ModelDescription* model() const override { return &model_; }
  void init(World& world) override;
  // Recomputes `bodies` from `q` (forward kinematics); velocities are the change since the last
  // refresh divided by `dt` when dt > 0, else zero.
  void refresh(double dt = 0.0);
  // q index of the angle of DOF `dofName` ("knee_l.flex"), or -1.
  int coordinateIndex(const std::string& dofName) const;

 private:
  ModelDescription model_;
};

// A world holding one PoseSystem named `name` for the model file (no simulator, no geometry:
// the renderer draws a ground plane at y = 0).
std::unique_ptr<World> makePoseWorld(const std::string& modelFile, const std::string& name = "character");

}  // namespace stuntman::render
