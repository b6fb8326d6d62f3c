// The throw verb: the ball's arc passes through the target, and a ball thrown at a body in
// another simulator (layered, §5.3) hands over its momentum through the collision actuator.
#include "../contact/scene_helpers.hpp"

#include <algorithm>
#include <cmath>

using namespace stuntman;
using namespace stuntman::test;

namespace {

// A crate (sim A) and the ball (sim B), a launcher; `extra` adds actuators.
std::unique_ptr<World> throwScene(const std::string& gravity, const std::string& crateAt, const std::string& extra) {
  return sceneWorld(
      "world: {duration: 3, gravity: " + gravity + "}\n"
      "systems:\n"
      "  - {name: crate, type: articulated, model: ../models/box.yaml, position: " + crateAt + "}\n"
      "  - {name: ball, type: articulated, model: ../models/ball.yaml, position: [5, 5, 5]}\n"
      "simulators:\n"
      "  - {name: crate_sim, type: featherstone, systems: [crate]}\n"
      "  - {name: ball_sim, type: featherstone, systems: [ball]}\n"
      "actuators:\n"
      "  - {name: launcher, type: ball_launcher, ball: ball}\n" + extra);
}

// Closest approach of the ball's centre to a fixed point over `seconds`.
double closestApproach(World& w, const Vec3& point, double seconds) {
  const System& ball = *w.findSystem("ball");
  double best = 1e9;
  const double end = w.time() + seconds;
  while (w.time() < end) {
    w.step();
    best = std::min(best, (comPosition(ball) - point).norm());
  }
  return best;
}

}  // namespace

TEST_CASE("a thrown ball's arc passes through the target under gravity", "[ball][scene]") {
  // Without gravity and without collisions the ball flies straight through the crate's COM,
  // from each kind of start point.
  for (const std::string from : {"from front", "from left", "from above", "-1 0.5 2"}) {
    auto w = throwScene("[0, 0, 0]", "[0, 1, 0]", "");
    w->execute("throw crate.box 3 " + from);
    INFO(from);
    CHECK(closestApproach(*w, Vec3(0, 1, 0), 1.5) < 2e-3);
  }
  // With gravity the ballistic aim still meets the target (a crate that does not move: on a
  // floor with ground contact it rests, so the throw sees its true position).
  auto w = throwScene("[0, -9.81, 0]", "[0, 0.1498, 0]",
                      "  - {name: contact, type: ground_contact, systems: [crate]}\n"
                      "geometries:\n  - {name: floor, type: plane}\n");
  w->runUntil(0.5);
  const Vec3 target = comPosition(*w->findSystem("crate"));
  w->execute("throw box 2 from front");  // 1.5 m in 0.75 s: 2.8 m of fall compensated
  const System& ball = *w->findSystem("ball");
  CHECK(comVelocity(ball).y() > 3.0);  // thrown upwards
  CHECK(closestApproach(*w, target, 1.0) < 2e-3);
}

TEST_CASE("a ball thrown at a body in another simulator transfers its momentum", "[ball][collision][scene]") {
  auto w = throwScene("[0, 0, 0]", "[0, 1, 0]", "  - {name: collision, type: collision, pairs: [\"ball:crate\"]}\n");
  const System& ball = *w->findSystem("ball");
  const System& crate = *w->findSystem("crate");
  w->execute("throw crate.box 4 from front");
  const Vec3 p0 = linearMomentum(ball) + linearMomentum(crate);
  CHECK(p0.x() == Approx(-8.0).epsilon(1e-6));  // 2 kg at 4 m/s towards -x
  w->runUntil(1.5);
  const Vec3 p1 = linearMomentum(ball) + linearMomentum(crate);
  INFO("ball " << linearMomentum(ball).transpose() << ", crate " << linearMomentum(crate).transpose());
  // The crate took a good share: an elastic-ish impact of 2 kg on 8 kg hands over 2 m/(m+M) (1+e).
  CHECK(linearMomentum(crate).x() < -3.0);
  CHECK(linearMomentum(ball).x() > -4.0);
  // Total momentum within 3 % (the two simulators see each other one step late).
  CHECK((p1 - p0).norm() < 0.03 * p0.norm());
}

TEST_CASE("throw refuses bad targets and directions", "[ball]") {
  auto w = throwScene("[0, 0, 0]", "[0, 1, 0]", "");
  CHECK_THROWS_WITH(w->execute("throw crate.lid 3"), Catch::Contains("no body 'lid'"));
  CHECK_THROWS_WITH(w->execute("throw box 3 from below"), Catch::Contains("front, back, left, right or above"));
  CHECK_THROWS_WITH(w->execute("throw box -3"), Catch::Contains("SPEED must be positive"));
  CHECK_THROWS_WITH(w->execute("throw ball 3"), Catch::Contains("no body 'ball'"));  // not at itself
}

namespace {

// A ball resting on the floor under its own simulator (`sleep_time` for it, or none), a crate
// the ball can be thrown at, a launcher and a push.
std::unique_ptr<World> restingBallScene(bool sleep, const std::string& launcher = "") {
  return sceneWorld(
      "world: {duration: 10}\n"
      "systems:\n"
      "  - {name: crate, type: articulated, model: ../models/box.yaml, position: [3, 0.1498, 0]}\n"
      "  - {name: ball, type: articulated, model: ../models/ball.yaml, position: [0, 0.3, 0]}\n"
      "geometries:\n  - {name: floor, type: plane}\n"
      "simulators:\n"
      "  - {name: crate_sim, type: featherstone, systems: [crate]" + std::string(sleep ? ", sleep_time: 0.5" : "") + "}\n"
      "  - {name: ball_sim, type: featherstone, systems: [ball]" + std::string(sleep ? ", sleep_time: 0.5" : "") + "}\n"
      "actuators:\n"
      "  - {name: contact, type: ground_contact}\n"
      "  - {name: collision, type: collision}\n"
      "  - {name: push, type: push}\n"
      "  - {name: launcher, type: ball_launcher, ball: ball" + launcher + "}\n");
}

}  // namespace

TEST_CASE("a parked ball goes back at rest to where it was before the throws, and sleeps there",
          "[ball][scene][sleep]") {
  auto w = restingBallScene(true, ", park_after: 1.5");
  System& ball = *w->findSystem("ball");
  w->runUntil(3.0);
  REQUIRE(ball.asleep);
  const Eigen::VectorXd rest = ball.q;
  w->execute("throw crate.box 6 from front");
  w->runUntil(3.5);
  w->execute("throw crate.box 5 from front");  // a second throw before the first is parked
  w->runUntil(4.9);
  CHECK((ball.q - rest).head<3>().norm() > 0.5);  // out there, not yet parked
  // Parked 1.5 s after the last throw: at rest where it was, then settling on its contact again.
  auto parked = [&w] {
    for (const LogEntry& e : w->logEntries())
      if (e.text == "ball parked") return true;
    return false;
  };
  while (!parked() && w->time() < 5.2) w->step();
  CHECK(w->time() == Approx(5.0).margin(2e-3));
  CHECK(ball.q == rest);
  CHECK(ball.v.isZero(0.0));
  w->runUntil(7.0);
  CHECK(ball.asleep);
  CHECK((ball.q - rest).head<3>().norm() < 2e-3);
}

TEST_CASE("a prop at rest falls asleep, keeps its contacts, and a throw, a push or a collision wakes it",
          "[ball][scene][sleep]") {
  auto w = restingBallScene(true);
  auto awake = restingBallScene(false);
  System& ball = *w->findSystem("ball");
  System& crate = *w->findSystem("crate");
  w->runUntil(3.0);
  awake->runUntil(3.0);
  REQUIRE(ball.asleep);
  REQUIRE(crate.asleep);
  CHECK(ball.v.isZero(0.0));
  // Its resting contact is still published, carrying the ball's weight (2 kg).
  double load = 0.0;
  for (const ContactRecord& c : w->contacts())
    if (c.system == &ball) load += c.force.y();
  CHECK(load == Approx(ball.model()->totalMass() * 9.81).epsilon(0.02));
  // Asleep, nothing moves (and the awake twin rests within 1 mm of it).
  const Eigen::VectorXd q = ball.q;
  w->runUntil(4.0);
  awake->runUntil(4.0);
  CHECK(ball.q == q);
  CHECK((ball.q - awake->findSystem("ball")->q).head<3>().norm() < 1e-3);

  // A throw places and wakes it: from there it flies bitwise as the awake twin's ball, into the
  // crate, whose collision wakes the crate too.
  const Vec3 crateAtRest = comPosition(crate);
  const std::string toss = "throw crate.box 6 from front";
  w->execute(toss);
  awake->execute(toss);
  CHECK_FALSE(ball.asleep);
  w->runUntil(4.6);
  awake->runUntil(4.6);
  // (The aim differs in round-off: it reads the crate, which rested asleep in one world.)
  CHECK((ball.q - awake->findSystem("ball")->q).norm() < 1e-9);
  CHECK((comPosition(crate) - comPosition(*awake->findSystem("crate"))).norm() < 1e-9);
  CHECK((comPosition(crate) - crateAtRest).norm() > 0.05);  // struck, woken, slid

  // Back at rest they sleep again; a push wakes the crate and moves it.
  w->runUntil(9.0);
  REQUIRE(crate.asleep);
  const Vec3 before = comPosition(crate);
  w->execute("push crate.box 400 0 0 0.2");
  CHECK_FALSE(crate.asleep);
  w->runUntil(9.5);
  CHECK((comPosition(crate) - before).norm() > 0.01);
}
