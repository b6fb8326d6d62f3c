// The toolkit's sagittal plane on the robot's model: the DOFs and lengths it resolves, the leg IK
// against the two-link chain it inverts, and the ankle strategy's equilibrium.
#include "stuntman/biped/sagittal_biped.hpp"

#include "biped_test_models.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace stuntman;
using namespace stuntman::biped;

namespace {

// The ankle relative to the hip from the angles, the chain legIk inverts: the thigh at
// φ = θp − hip from straight down toward +x, the shank at φ − knee (docs/model_format.md signs).
Vec3 ankleFromAngles(const Biped& b, const LegAngles& a, double pitch) {
  const double phi = pitch - a.hip, shank = phi - a.knee;
  return {b.thigh * std::sin(phi) + b.shank * std::sin(shank), -b.thigh * std::cos(phi) - b.shank * std::cos(shank), 0.0};
}

}  // namespace

TEST_CASE("the sagittal biped resolves the robot's DOFs and lengths from the model", "[biped]") {
  const auto& c = stuntman::test::robot();
  Biped b;
  b.resolve(c.model, c.channels);
  for (int s = 0; s < 2; ++s) {
    CHECK(b.leg[s].hip.ok());
    CHECK(b.leg[s].knee.ok());
    CHECK(b.leg[s].ankle.ok());
    CHECK(c.channels[static_cast<size_t>(b.leg[s].knee.ch)].name == (s == kLeft ? "knee_l.flex" : "knee_r.flex"));
  }
  CHECK(b.thigh == c.body.leg[0].thighLength);
  CHECK(b.shank == c.body.leg[0].shankLength);
  CHECK(b.heel < 0.0);
  CHECK(b.toe > 0.0);
  CHECK(b.mass == Approx(89.57).margin(1e-9));
  CHECK(b.footMass > 0.0);
  CHECK(b.footMass < 0.05 * b.mass);
}

TEST_CASE("the sagittal leg IK puts the ankle where asked, the sole flat", "[biped]") {
  const auto& c = stuntman::test::robot();
  Biped b;
  b.resolve(c.model, c.channels);
  const double reach = b.thigh + b.shank;
  for (double pitch : {-0.6, 0.0, 0.4})
    for (double x : {-0.3, 0.0, 0.25})
      for (double fraction : {0.5, 0.8, 0.97}) {
        const double y = -std::sqrt(std::max(0.0, fraction * fraction * reach * reach - x * x));
        const Vec3 d(x, y, 0.0);
        if (d.norm() < 0.25) continue;
        const LegAngles a = legIk(b, d, pitch);
        INFO("pitch " << pitch << " d " << d.transpose());
        CHECK((ankleFromAngles(b, a, pitch) - d).norm() < 1e-9);
        CHECK(a.knee > 0.0);                                       // the knee bends forward
        CHECK(std::abs(pitch - a.hip - a.knee + a.ankle) < 1e-12);  // the foot's world pitch: flat
      }
  // Out of reach: the straightest leg, pointing at the target.
  const LegAngles far = legIk(b, Vec3(0.3, -2.0, 0.0), 0.0);
  const Vec3 got = ankleFromAngles(b, far, 0.0);
  CHECK(got.norm() == Approx(reach - 1e-3).margin(1e-9));
  CHECK(std::atan2(got.x(), -got.y()) == Approx(std::atan2(0.3, 2.0)).margin(1e-9));
}

TEST_CASE("the ankle strategy cancels gravity's moment and springs toward d_ref", "[biped]") {
  const double m = 80.0;
  // At d_ref and at rest: only gravity's m g d, opposed.
  CHECK(ankleStrategy(m, 0.05, 0.05, 0.0, 400.0, 40.0) == Approx(-m * kG * 0.05));
  // Ahead of d_ref, moving forward: a larger backward torque.
  CHECK(ankleStrategy(m, 0.08, 0.05, 0.1, 400.0, 40.0) == Approx(-(m * kG * 0.08 + 400.0 * 0.03 + 40.0 * 0.1)));
  CHECK(torsoTorque(0.1, 0.0, 0.5, 300.0, 30.0) == Approx(300.0 * 0.1 - 30.0 * 0.5));
}
