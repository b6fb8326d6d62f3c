// `ball_launcher`: the `throw TARGET SPEED [from front|back|left|right|above | X Y Z]` verb.
// Puts its ball (a free-root prop, e.g. assets/models/ball.yaml) at a start point `distance` from
// the target body's centre of mass and gives it the velocity that reaches that point.
//
// Start point: the target's COM plus `distance` along a direction taken from the target system's
// root body (characters face their root's +x and have their right on +z: docs/model_format.md):
//   front +x, back -x, right +z, left -z (their horizontal parts), above world +y;
// or an explicit world point X Y Z.
// Aim: the flight time is τ = |T - p0| / SPEED and the launch velocity
//   v0 = (T - p0)/τ - ½ g τ
// makes the ballistic path p0 + v0 t + ½ g t² pass through T at t = τ (gravity compensated;
// SPEED is then the mean speed along the chord). With `lead`, T is the target's COM moved on by
// its current velocity over τ.
// The ball's own state is set (it is the user's prop, not a controller): position, identity
// orientation, zero spin, v0; then its simulator refreshes the body states. The ball should have
// its own simulator (layered, §5.3), so the throw does not disturb the target's integration.
// Parking (`park_after` > 0): that long after a throw the ball is put back, at rest, where it was
// before it (a stagehand picking it up): a ball has no rolling resistance in the contact model, so
// once it has hit it would roll on to the end of the scene, costing a simulated body all along
// (and, under a simulator with sleep_time, it then sleeps again where it was parked).
#include "body_reference.hpp"

#include "stuntman/plugin.hpp"

#include <cmath>
#include <cstdio>

namespace stuntman {

namespace {

class BallLauncher : public Actuator {
 public:
  void configure(const Params& p) override {
    ballName_ = p.getString("ball");
    distance_ = p.getDouble("distance");
    lead_ = p.getBool("lead");
    compensateGravity_ = p.getBool("compensate_gravity");
    parkAfter_ = p.getDouble("park_after");
  }

  void init(World& world) override {
    ball_ = ballName_.empty() ? (systems.empty() ? nullptr : systems[0]) : world.findSystem(ballName_);
    if (!ball_)
      throw SceneError(params().where("ball"), ballName_.empty() ? "name the ball: 'ball: NAME' or 'systems: [NAME]'"
                                                                  : "no system named '" + ballName_ + "'");
    const ModelDescription* m = ball_->model();
    if (!m || m->joints.empty() || m->joints[0].type != JointType::Free)
      throw SceneError(params().where("ball"), "the ball '" + ball_->name() + "' needs a model with a free root joint");
    for (const auto& s : world.systems())
      if (s.get() != ball_ && s->model()) targets_.push_back(s.get());
    world.commands().add({"throw",
                          {{"target", ArgType::Word}, {"speed", ArgType::Number}, {"from", ArgType::Rest, true}},
                          "throw the ball at a body (system.body or body) at SPEED m/s, from front|back|left|right|above "
                          "or from X Y Z",
                          name(), [this](World& w, const Command& c) { launch(w, c); }});
  }

  void shutdown(World& world) override { world.commands().remove(name()); }

  void afterStep(World& world) override {
    if (!parking_ || world.time() < parkAt_) return;
    parking_ = false;
    ball_->q = parkedQ_;
    ball_->v.setZero();
    ball_->asleep = false;
    refreshBall(world);
    world.log("info", name(), ball_->name() + " parked");
  }

 private:
  void launch(World& world, const Command& c) {
    const BodyReference target = resolveBody(c.word(0), targets_);
    const double speed = c.number(1);
    if (!(speed > 0.0)) throw CommandError("throw: SPEED must be positive, found " + c.word(1));
    const Vec3 com = bodyCom(target);
    const Vec3 p0 = startPoint(c, *target.system, com);
    const Vec3 g = world.settings().gravity;
    // Aim: flight time from the chord, then the target's motion over it.
    double tau = (com - p0).norm() / speed;
    Vec3 aim = com;
    if (lead_) {
      const BodyState& b = target.system->bodies[static_cast<size_t>(target.body)];
      aim = com + b.pointVelocity(com) * tau;
      tau = (aim - p0).norm() / speed;
    }
    if (!(tau > 0.0)) throw CommandError("throw: the start point is at the target");
    const Vec3 v0 = (aim - p0) / tau - (compensateGravity_ ? Vec3(0.5 * g * tau) : Vec3::Zero());
    // Where the ball goes back to (park_after): where it was before the first of the throws since
    // it was last parked.
    if (parkAfter_ > 0.0) {
      if (!parking_) parkedQ_ = ball_->q;
      parking_ = true;
      parkAt_ = world.time() + parkAfter_;
    }
    place(world, p0, v0);
    char text[200];
    std::snprintf(text, sizeof text, "%s from (%.3f, %.3f, %.3f) at (%.3f, %.3f, %.3f) m/s, arrives in %.3f s",
                  ball_->name().c_str(), p0.x(), p0.y(), p0.z(), v0.x(), v0.y(), v0.z(), tau);
    world.log("info", name(), text);
  }

  Vec3 startPoint(const Command& c, const System& target, const Vec3& com) const {
    std::vector<std::string> words(c.args.begin() + 2, c.args.end());
    if (words.empty()) words = {"from", "front"};
    if (words.size() == 3) {
      try {
        return Vec3(std::stod(words[0]), std::stod(words[1]), std::stod(words[2]));
      } catch (const std::exception&) {
        throw CommandError("throw: expected X Y Z numbers, found '" + words[0] + " " + words[1] + " " + words[2] + "'");
      }
    }
    if (words.size() != 2 || words[0] != "from")
      throw CommandError("throw: expected 'from front|back|left|right|above' or X Y Z after the speed");
    const Mat3& R = target.bodies[0].R;
    auto horizontal = [](Vec3 d) {
      d.y() = 0.0;
      return d.norm() > 1e-9 ? Vec3(d.normalized()) : Vec3::UnitX();
    };
    Vec3 dir;
    const std::string& side = words[1];
    if (side == "front") dir = horizontal(R.col(0));
    else if (side == "back") dir = -horizontal(R.col(0));
    else if (side == "right") dir = horizontal(R.col(2));
    else if (side == "left") dir = -horizontal(R.col(2));
    else if (side == "above") dir = Vec3::UnitY();
    else throw CommandError("throw: from where? expected front, back, left, right or above, found '" + side + "'");
    return com + distance_ * dir;
  }

  // The ball's free root at p0 (world), identity orientation in its joint frame, velocity v0.
  void place(World& world, const Vec3& p0, const Vec3& v0) {
    const JointDescription& root = ball_->model()->joints[0];
    const Mat3 R_joint = root.parentRotation.toRotationMatrix();
    ball_->asleep = false;  // (a parked ball sleeps under a simulator with sleep_time)
    ball_->q.setZero();
    ball_->v.setZero();
    ball_->q.segment<3>(0) = R_joint.transpose() * (p0 - root.parentPosition);
    ball_->q[6] = 1.0;  // quaternion (x, y, z, w)
    // Body twist [ω; v] in body axes; the body axes are the joint frame's.
    ball_->v.segment<3>(3) = R_joint.transpose() * v0;
    refreshBall(world);
  }

  void refreshBall(World& world) {
    for (const auto& sim : world.simulators())
      for (System* s : sim->systems)
        if (s == ball_) sim->refreshBodies();
  }

  std::string ballName_;
  double distance_ = 1.5;
  bool lead_ = true, compensateGravity_ = true;
  double parkAfter_ = 0.0;  // s; 0: never
  bool parking_ = false;    // a throw is out; the ball goes back to parkedQ_ at parkAt_
  double parkAt_ = 0.0;
  Eigen::VectorXd parkedQ_;
  System* ball_ = nullptr;
  std::vector<System*> targets_;
};

const ParamDecl kParams[] = {
    {"ball", STUNTMAN_PARAM_STRING, "", "", 1, 0, "the ball system (default: this actuator's first system)"},
    {"distance", STUNTMAN_PARAM_DOUBLE, "1.5", "m", 0.05, 1000, "start distance from the target's centre of mass"},
    {"lead", STUNTMAN_PARAM_BOOL, "true", "", 1, 0, "aim where the target will be (its current velocity)"},
    {"compensate_gravity", STUNTMAN_PARAM_BOOL, "true", "", 1, 0, "aim a ballistic arc through the target"},
    {"park_after", STUNTMAN_PARAM_DOUBLE, "0", "s", 0.0, 1e9,
     "this long after a throw the ball goes back, at rest, to where it was before it (0: never)"},
};

}  // namespace

}  // namespace stuntman

STUNTMAN_PLUGIN("stuntman-ball", "1.0.0",
                STUNTMAN_TYPE(Actuator, "ball_launcher", stuntman::BallLauncher, stuntman::kParams,
                              "the `throw TARGET SPEED [from ...]` verb for a ball prop"))
