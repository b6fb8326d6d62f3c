// ground_contact in real scenes (featherstone RK4 at the world's default 0.5 ms step): resting,
// stick and slip on slopes, sliding deceleration, the bounce of a ball, resting on stairs.
#include "scene_helpers.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

using namespace stuntman;
using namespace stuntman::test;

namespace {

constexpr double kG = 9.81;

// A scene with one prop (box or ball) on the given geometries, under ground_contact.
std::string propScene(const std::string& model, const std::string& systemExtra, const std::string& geometries,
                      const std::string& contactExtra, double duration = 5, double timestep = 0.0005) {
  return "world: {duration: " + num(duration) + ", timestep: " + num(timestep) + ", control_step: " + num(timestep) + "}\n"
         "systems:\n"
         "  - {name: prop, type: articulated, model: ../models/" + model + ".yaml, " + systemExtra + "}\n"
         "geometries:\n" + geometries +
         "simulators:\n"
         "  - {name: sim, type: featherstone, systems: [prop]}\n"
         "actuators:\n"
         "  - {name: contact, type: ground_contact, systems: [prop]" + contactExtra + "}\n";
}

const char* kFloor = "  - {name: floor, type: plane}\n";

// Lowest corner height of the box prop (its 0.4 x 0.3 x 0.3 collision box).
double lowestCorner(const System& s) {
  double lo = 1e9;
  for (int k = 0; k < 8; ++k) {
    const Vec3 c(k & 1 ? 0.2 : -0.2, k & 2 ? 0.15 : -0.15, k & 4 ? 0.15 : -0.15);
    lo = std::min(lo, s.bodies[0].toWorld(c).y());
  }
  return lo;
}

}  // namespace

TEST_CASE("a box dropped on the plane settles: shallow, still, and contacts published", "[contact][scene]") {
  auto w = sceneWorld(propScene("box", "position: [0, 0.2, 0]", kFloor, ""));
  System& box = *w->findSystem("prop");
  w->runUntil(2.0);
  // The last second: no jitter.
  double maxSpeed = 0, yMin = 1e9, yMax = -1e9, deepest = 0;
  while (w->time() < 3.0 - 1e-9) {
    w->step();
    maxSpeed = std::max(maxSpeed, comVelocity(box).norm());
    const double y = comPosition(box).y();
    yMin = std::min(yMin, y), yMax = std::max(yMax, y);
    deepest = std::min(deepest, lowestCorner(box));
  }
  // Static sink: m g / (4 k_n) = 8 * 9.81 / 4e5 = 0.196 mm; bound 0.5 mm.
  CHECK(-deepest < 0.5e-3);
  CHECK(-deepest > 0.1e-3);
  CHECK(maxSpeed < 1e-4);
  CHECK(yMax - yMin < 1e-6);
  // Four corners on the floor carry the weight.
  int count = 0;
  Vec3 total = Vec3::Zero();
  for (const ContactRecord& c : w->contacts())
    if (c.system == &box) ++count, total += c.force;
  CHECK(count == 4);
  CHECK(total.y() == Approx(8.0 * kG).epsilon(1e-3));
}

TEST_CASE("a box lifted off the plane between steps feels no contact at the next step", "[contact][scene]") {
  // The first stage of a step reuses the forces afterStep found at the committed state; a state
  // written from outside since then (a script, the viewer's drag) must not see them.
  auto w = sceneWorld(propScene("box", "position: [0, 0.2, 0]", kFloor, ""));
  System& box = *w->findSystem("prop");
  w->runUntil(1.0);
  REQUIRE(w->contacts().size() >= 4);
  box.q[1] += 0.05;
  box.v.setZero();
  for (const auto& sim : w->simulators()) sim->refreshBodies();
  w->step();
  // Free fall over the step, RK4-exact for a constant force: v_y = -g h (with a stale first
  // stage the floor's support, m g, would add g h / 6).
  const double h = w->settings().timestep;
  CHECK(comVelocity(box).y() == Approx(-kG * h).epsilon(1e-9));
  CHECK(w->contacts().empty());
}

TEST_CASE("a block on a slope stays when tan(angle) < mu and slides when tan(angle) > mu", "[contact][scene]") {
  for (double mu : {0.4, 0.6, 1.0}) {
    for (double tanA : {mu - 0.1, mu + 0.1}) {
      const double a = std::atan(tanA);
      const Vec3 n(-std::sin(a), std::cos(a), 0);
      // The box's bottom face on the slope, 1 mm above it, turned to match.
      const Vec3 centre = Vec3(0, 0, 0) + (0.15 + 0.001) * n;
      const std::string sys = "position: [" + num(centre.x()) + ", " + num(centre.y()) + ", 0], rotation: [0, 0, " + num(a) + "]";
      auto w = sceneWorld(propScene("box", sys, "  - {name: hill, type: slope, angle: " + num(a) + "}\n",
                                    ", friction: " + num(mu), 3));
      System& box = *w->findSystem("prop");
      w->runUntil(0.5);
      const Vec3 p0 = comPosition(box), v0 = comVelocity(box);
      w->runUntil(2.5);
      const Vec3 p1 = comPosition(box), v1 = comVelocity(box);
      const Vec3 downhill = -Vec3(std::cos(a), std::sin(a), 0);
      INFO("mu " << mu << " tan(angle) " << tanA);
      if (tanA < mu) {
        CHECK((p1 - p0).norm() < 1e-4);  // sticks: not even creeping
      } else {
        // Slides with a = g (sin - mu cos) down the slope.
        const double expected = kG * (std::sin(a) - mu * std::cos(a));
        CHECK((v1 - v0).dot(downhill) / 2.0 == Approx(expected).epsilon(0.02));
        CHECK((p1 - p0).dot(downhill) > 0.2);
      }
    }
  }
}

TEST_CASE("a sliding block decelerates at mu g", "[contact][scene]") {
  for (double mu : {0.4, 0.6, 1.0}) {
    const double sink = 8.0 * kG / 4e5;
    auto w = sceneWorld(propScene("box", "position: [0, " + num(0.15 - sink) + ", 0], velocity: [4, 0, 0]", kFloor,
                                  ", friction: " + num(mu), 2));
    System& box = *w->findSystem("prop");
    // Measure between 0.1 s (landing transients gone) and while still clearly sliding.
    w->runUntil(0.1);
    const double t0 = w->time(), vx0 = comVelocity(box).x();
    const double tEnd = t0 + 0.8 * vx0 / (mu * kG);
    w->runUntil(tEnd);
    const double decel = (vx0 - comVelocity(box).x()) / (w->time() - t0);
    INFO("mu " << mu);
    CHECK(decel == Approx(mu * kG).epsilon(0.01));
    // And it stops: the anchors hold it still once slow.
    w->runUntil(2.0);
    CHECK(std::abs(comVelocity(box).x()) < 1e-3);
  }
}

namespace {

// The clamped linear spring-damper with gravity, solved in closed form: a mass m arriving at
// speed vIn on a spring k, damper c (force k x + c ẋ, never negative). Returns the rebound speed
// and the penetration at separation (the force reaches zero while x > 0).
struct Rebound {
  double speed = 0, depth = 0;
};
Rebound analyticRebound(double m, double k, double c, double g, double vIn) {
  const double w0 = std::sqrt(k / m), zeta = c / (2 * std::sqrt(k * m)), wd = w0 * std::sqrt(1 - zeta * zeta);
  const double xs = m * g / k;  // static sink
  // x = xs + y, y'' + 2ζω y' + ω² y = 0, y(0) = -xs, y'(0) = vIn.
  const double A = -xs, B = (vIn + zeta * w0 * A) / wd;
  auto x = [&](double t) { return xs + std::exp(-zeta * w0 * t) * (A * std::cos(wd * t) + B * std::sin(wd * t)); };
  auto xd = [&](double t) {
    const double e = std::exp(-zeta * w0 * t);
    return e * ((-zeta * w0 * A + wd * B) * std::cos(wd * t) + (-zeta * w0 * B - wd * A) * std::sin(wd * t));
  };
  auto force = [&](double t) { return k * x(t) + c * xd(t); };
  // March to the first sign change of the force, then bisect.
  double lo = 1e-9, hi = lo;
  const double dt = 1e-6;
  while (force(hi) > 0) lo = hi, hi += dt;
  for (int i = 0; i < 80; ++i) {
    const double mid = 0.5 * (lo + hi);
    (force(mid) > 0 ? lo : hi) = mid;
  }
  return {-xd(lo), x(lo)};
}

}  // namespace

TEST_CASE("a dropped ball rebounds as the linear spring-damper predicts", "[contact][scene]") {
  // The apex after the first bounce against the closed-form rebound, at the default step and at
  // a fifth of it: the contact's onset and end fall inside steps (kinks RK4 does not resolve), so
  // the error shrinks with h (measured: 2.0 % -> 0.11 % for c = 300).
  const double m = 2.0, r = 0.1, k = 1e5, drop = 0.5;
  for (double c : {30.0, 100.0, 300.0}) {
    const double vIn = std::sqrt(2 * kG * drop);
    const Rebound rb = analyticRebound(m, k, c, kG, vIn);
    // Apex after the first bounce: from the separation height, at the rebound speed.
    const double apexExpected = r - rb.depth + rb.speed * rb.speed / (2 * kG);
    double error[2] = {0, 0};
    for (int run = 0; run < 2; ++run) {
      const double h = run == 0 ? 0.0005 : 0.0001;
      auto w = sceneWorld(propScene("ball", "position: [0, " + num(r + drop) + ", 0]", kFloor,
                                    ", stiffness: " + num(k) + ", damping: " + num(c), 2, h));
      System& ball = *w->findSystem("prop");
      bool touched = false;
      double apex = 0;
      while (w->time() < 2.0) {
        w->step();
        const double y = comPosition(ball).y();
        if (y < r) touched = true;
        if (touched && comVelocity(ball).y() > 0) apex = std::max(apex, y);
        if (touched && apex > 0 && comVelocity(ball).y() < 0) break;
      }
      error[run] = std::abs(apex - apexExpected) / apexExpected;
      INFO("c " << c << " N*s/m, h " << h << " s: restitution " << rb.speed / vIn << ", apex " << apex
                << " m, expected " << apexExpected << " m");
      CHECK(error[run] < (run == 0 ? 0.025 : 0.003));
    }
    CHECK(error[1] < error[0] / 5);
    // The clamp matters: an unclamped (Kelvin-Voigt) contact would also pull during the rebound
    // and return only exp(-ζπ/sqrt(1-ζ²)) of the speed.
    const double zeta = c / (2 * std::sqrt(k * m));
    CHECK(rb.speed / vIn > std::exp(-zeta * M_PI / std::sqrt(1 - zeta * zeta)));
  }
}

TEST_CASE("a box dropped on stairs rests on the step it was dropped on", "[contact][scene]") {
  // Treads of 0.5 m at heights 0.2, 0.4, 0.6; the box dropped 10 cm above the middle of tread 2.
  const std::string stairs = std::string(kFloor) + "  - {name: stairs, type: stairs, rise: 0.2, run: 0.5, count: 3, width: 1}\n";
  auto w = sceneWorld(propScene("box", "position: [0.75, " + num(0.4 + 0.15 + 0.1) + ", 0]", stairs, "", 3));
  System& box = *w->findSystem("prop");
  w->runUntil(3.0);
  const Vec3 p = comPosition(box);
  CHECK(p.x() == Approx(0.75).margin(0.01));
  CHECK(p.y() == Approx(0.55).margin(1e-3));
  CHECK(comVelocity(box).norm() < 1e-3);
  // It touches the stairs only, not the floor under them.
  for (const ContactRecord& c : w->contacts())
    if (c.system == &box) CHECK(c.other->name() == "stairs");
}

TEST_CASE("log_contacts lists the contacts per step", "[contact][scene]") {
  auto w = sceneWorld(propScene("box", "position: [0, 0.149, 0]", kFloor, ", log_contacts: true"));
  w->step();
  w->step();
  int lines = 0;
  for (const LogEntry& e : w->logEntries())
    if (e.category == "contact") {
      ++lines;
      CHECK_THAT(e.text, Catch::Contains("prop.box.box0.corner") && Catch::Contains("on floor"));
    }
  CHECK(lines == 2);
  // Off again through `set`.
  w->execute("set contact.log_contacts false");
  w->step();
  int after = 0;
  for (const LogEntry& e : w->logEntries()) after += e.category == "contact";
  CHECK(after == 2);
}

TEST_CASE("the contact demo scene runs headless and lists its contacts on request", "[contact][scene][demo]") {
  auto w = loadScene(STUNTMAN_SOURCE_DIR "/assets/scenes/contact_demo.yaml", pluginRegistry());
  REQUIRE(w->runUntil(2.1) == StepStatus::Ok);
  int listings = 0;
  bool thrown = false;
  for (const LogEntry& e : w->logEntries()) {
    listings += e.category == "contact" && e.source == "contact";
    thrown |= e.source == "launcher" && e.text.find("arrives in") != std::string::npos;
  }
  CHECK(listings == 10);  // every step from t = 2.0 s while log_contacts was on (5 ms)
  CHECK(thrown);
  // The box dropped over tread 3 (0.51 m) rests there.
  CHECK(comPosition(*w->findSystem("stair_box")).y() == Approx(0.51 + 0.15).margin(2e-3));
}

// Issue 8: at c_n = 1000 N s/m the robot's toe and heel damped its 0.0137 kg m^2 foot past explicit
// RK4's limit at 0.5 ms (with the ankle's kd = 50): while the walk shifted its weight, 23 % of the
// feet's points that were in the ground (up to 1.8 mm deep) carried no load, a spurious velocity,
// clipped each step, reading them as separating. The model's ankle armature (make_characters.py)
// keeps the foot inside the limit.
TEST_CASE("the robot's feet while it walks: points in the ground carry load", "[contact][scene][robot]") {
  auto w = loadScene(STUNTMAN_SOURCE_DIR "/assets/scenes/robot_walk.yaml", pluginRegistry());
  System& robot = *w->findSystem("robot");
  const ModelDescription& m = *robot.model();
  std::vector<int> feet;
  for (size_t i = 0; i < m.bodies.size(); ++i)
    if (m.bodies[i].name.rfind("foot", 0) == 0) feet.push_back(static_cast<int>(i));
  REQUIRE(feet.size() == 2);
  int penetrating = 0, unloaded = 0;
  double deepestUnloaded = 0.0, load = 0.0;
  while (w->time() < 6.0 - 1e-9) {
    w->step();
    for (const ContactRecord& c : w->contacts()) {
      if (c.system != &robot || std::find(feet.begin(), feet.end(), c.body) == feet.end()) continue;
      load += c.force.y() * w->settings().timestep;
      if (c.point.y() >= -0.2e-3) continue;  // (a point source's witness is the point itself)
      ++penetrating;
      if (c.force.y() < 1.0) ++unloaded, deepestUnloaded = std::max(deepestUnloaded, -c.point.y());
    }
  }
  INFO(unloaded << " of " << penetrating << " penetrating records carry < 1 N, the deepest "
                << deepestUnloaded * 1e3 << " mm");
  CHECK(penetrating > 20000);                 // 4 points x 12000 steps, the swing foot's off
  CHECK(unloaded < penetrating / 200);        // was 23 % (a lift-off's last steps are < 0.1 %)
  CHECK(deepestUnloaded < 1e-3);              // was 1.8 mm
  // The feet carried the weight (the walk starts from rest and has not fallen).
  CHECK(load / 6.0 == Approx(m.totalMass() * kG).epsilon(0.05));
}
