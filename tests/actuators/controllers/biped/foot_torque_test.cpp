// Ankle torques within the sole: the centre of pressure of the foot's moment stays on the sole.
#include "stuntman/biped/foot_torque.hpp"

#include "biped_test_models.hpp"
#include "stuntman/object.hpp"
#include "stuntman/sensors.hpp"

#include <catch2/catch.hpp>

using namespace stuntman;
using namespace stuntman::biped;

namespace {

// A standing character's System (state and bodies), servos off.
struct Standing {
  const stuntman::test::Character& c = stuntman::test::skeleton();
  System system;
  ControlOutput out;
  Standing() : out(c.model) {
    system.q = Eigen::VectorXd::Zero(c.model.positionCount());
    system.v = Eigen::VectorXd::Zero(c.model.dofCount());
    system.q[1] = c.model.standingRootHeight;
    system.q[6] = 1.0;
    system.bodies = poseBodies(c.model, system.q, system.v);
    for (size_t i = 0; i < out.size(); ++i) out.limp(i);
  }
  // The centre of pressure (foot frame x, z) the ground needs for the ankle's whole torque.
  Vec2 cop(const LegModel& leg, double load) const {
    const std::array<Vec3, 2> axis = ankleAxes(c.model, leg, system.bodies, system);
    Vec3 m = Vec3::Zero();
    for (int i = 0; i < 2; ++i) m += out[static_cast<size_t>(leg.ankle[i].ch)].torque * axis[static_cast<size_t>(i)];
    return {-m.z() / load, m.x() / load};
  }
};

}  // namespace

TEST_CASE("ankle torques inside the sole pass unchanged", "[biped]") {
  Standing s;
  const LegModel& leg = s.c.body.leg[0];
  const auto added = addAnkleTorquesWithinSole(s.c.model, leg, s.system, s.out, {5.0, -3.0}, 440.0, 0.01);
  CHECK(added[0] == Approx(5.0));
  CHECK(added[1] == Approx(-3.0));
}

TEST_CASE("ankle torques beyond the toe and the edge are cut to the sole", "[biped]") {
  Standing s;
  const double N = 440.0, margin = 0.01;
  for (int side = 0; side < 2; ++side) {
    INFO("side " << side);
    const LegModel& leg = s.c.body.leg[static_cast<size_t>(side)];
    for (size_t i = 0; i < s.out.size(); ++i) s.out[i].torque = 0.0;
    // Large torques of both signs: the COP lands on the sole's border, shrunk by the margin.
    for (double tf : {-400.0, 400.0})
      for (double ti : {-400.0, 400.0}) {
        for (size_t i = 0; i < s.out.size(); ++i) s.out[i].torque = 0.0;
        addAnkleTorquesWithinSole(s.c.model, leg, s.system, s.out, {tf, ti}, N, margin);
        const Vec2 p = s.cop(leg, N);
        CHECK(p.x() >= leg.sole.heel + margin - 1e-9);
        CHECK(p.x() <= leg.sole.toe - margin + 1e-9);
        CHECK(p.y() >= leg.sole.left + margin - 1e-9);
        CHECK(p.y() <= leg.sole.right - margin + 1e-9);
        // On the border: at the heel or the toe, and at an edge.
        CHECK(std::min(std::abs(p.x() - leg.sole.heel - margin), std::abs(p.x() - leg.sole.toe + margin)) < 1e-9);
        CHECK(std::min(std::abs(p.y() - leg.sole.left - margin), std::abs(p.y() - leg.sole.right + margin)) < 1e-9);
      }
  }
}

TEST_CASE("an unloaded foot takes no added ankle torque; a negative margin cuts nothing", "[biped]") {
  Standing s;
  const LegModel& leg = s.c.body.leg[1];
  auto added = addAnkleTorquesWithinSole(s.c.model, leg, s.system, s.out, {30.0, 10.0}, 0.0, 0.01);
  CHECK(added[0] == Approx(0.0).margin(1e-12));
  CHECK(added[1] == Approx(0.0).margin(1e-12));
  added = addAnkleTorquesWithinSole(s.c.model, leg, s.system, s.out, {30.0, 10.0}, 0.0, -1.0);
  CHECK(added[0] == 30.0);
  CHECK(added[1] == 10.0);
}
