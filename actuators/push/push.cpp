// `push`: an external force on a body for a while, from the console or a scene's timeline:
//   push BODY FX FY FZ SECONDS [X Y Z]
// F (N) in the world frame, applied at the body-frame point X Y Z (m; default the body's centre
// of mass) as it moves, for SECONDS from the step the command runs in.
//
// Timing: the force is held constant over whole integrator steps — the N = max(1, round(T/h))
// steps starting at the command's time — so RK4 never sees a jump inside a step and the impulse
// is exactly F·N·h (= F·T when T is a multiple of h). A step is on when its start time t (the
// world's clock during exert) is in [start, start + N h), tested at half-step margins against
// rounding. Up to kMaxPushes pushes overlap; the verb refuses more.
#include "body_reference.hpp"

#include "stuntman/plugin.hpp"

#include <array>
#include <cmath>

namespace stuntman {

namespace {

constexpr size_t kMaxPushes = 32;

struct ActivePush {
  System* system = nullptr;
  int body = 0;
  Vec3 force = Vec3::Zero();   // world, N
  Vec3 local = Vec3::Zero();   // body frame, m
  double start = 0.0, end = 0.0;
};

class Push : public Actuator {
 public:
  void init(World& world) override {
    candidates_ = systems;
    if (candidates_.empty())
      for (const auto& s : world.systems()) candidates_.push_back(s.get());
    world.commands().add({"push",
                          {{"body", ArgType::Word},
                           {"fx", ArgType::Number},
                           {"fy", ArgType::Number},
                           {"fz", ArgType::Number},
                           {"seconds", ArgType::Number},
                           {"x", ArgType::Number, true},
                           {"y", ArgType::Number, true},
                           {"z", ArgType::Number, true}},
                          "push a body (system.body or body) with a world force (N) for SECONDS, at a body point",
                          name(), [this](World& w, const Command& c) { start(w, c); }});
  }

  void shutdown(World& world) override { world.commands().remove(name()); }

  void exert(World& world, Stage& stage) override {
    const double t = world.time();
    for (const ActivePush& p : pushes_) {
      if (!p.system || t < p.start || t >= p.end) continue;
      SystemStage* st = stage.find(p.system);
      if (!st) continue;
      const BodyState& b = st->bodies[static_cast<size_t>(p.body)];
      st->wrenches[static_cast<size_t>(p.body)].addForceAt(b.toWorld(p.local), p.force);
    }
  }

  void afterStep(World& world) override {
    // Free the slots of finished pushes; a pushed system stays awake (System::asleep).
    for (ActivePush& p : pushes_) {
      if (p.system && world.time() >= p.end) p.system = nullptr;
      if (p.system && world.time() >= p.start) p.system->asleep = false;
    }
  }

 private:
  void start(World& world, const Command& c) {
    const BodyReference ref = resolveBody(c.word(0), candidates_);
    const double seconds = c.number(4);
    if (!(seconds > 0.0)) throw CommandError("push: SECONDS must be positive, found " + c.word(4));
    if (c.has(5) && !(c.has(6) && c.has(7))) throw CommandError("push: give the point as all three of X Y Z");
    ActivePush p;
    p.system = ref.system;
    p.body = ref.body;
    p.force = Vec3(c.number(1), c.number(2), c.number(3));
    p.local = c.has(5) ? Vec3(c.number(5), c.number(6), c.number(7))
                       : ref.system->model()->bodies[static_cast<size_t>(ref.body)].com;
    const double h = world.settings().timestep;
    const double steps = std::max(1.0, std::round(seconds / h));
    p.start = world.time() - 0.5 * h;
    p.end = world.time() + (steps - 0.5) * h;
    for (ActivePush& slot : pushes_)
      if (!slot.system) {
        slot = p;
        p.system->asleep = false;  // from this step on
        return;
      }
    throw CommandError("push: " + std::to_string(kMaxPushes) + " pushes are already active");
  }

  std::vector<System*> candidates_;
  std::array<ActivePush, kMaxPushes> pushes_{};
};

}  // namespace

}  // namespace stuntman

STUNTMAN_PLUGIN("stuntman-push", "1.0.0",
                STUNTMAN_TYPE_NOPARAMS(Actuator, "push", stuntman::Push,
                                       "the `push BODY FX FY FZ SECONDS [X Y Z]` verb: external forces"))
