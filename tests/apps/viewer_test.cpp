// The viewer's GL-free parts: console (commands, errors, history, completion), playback (speed,
// pause, single steps, reset, rewind) and the mouse push's force and command.
#include "stuntman/model_io.hpp"
#include "stuntman/render/pose_system.hpp"
#include "stuntman/viewer/console.hpp"
#include "stuntman/viewer/mouse_push.hpp"
#include "stuntman/viewer/playback.hpp"

#include <catch2/catch.hpp>

using namespace stuntman;
using namespace stuntman::viewer;

namespace {

const std::string kModel = std::string(STUNTMAN_SOURCE_DIR) + "/tests/apps/data/reference_character.yaml";

// An actuator with one declared parameter, so that `set` and its completion have a target.
const ParamDecl kSpringParams[] = {
    {"stiffness", STUNTMAN_PARAM_DOUBLE, "50", "N/m", 0.0, 1e6, "spring constant"},
    {"enabled", STUNTMAN_PARAM_BOOL, "true", "", 1.0, 0.0, "on or off"},
};
class Spring : public Actuator {};

std::unique_ptr<World> testWorld(double timestep = 0.01) {
  auto w = std::make_unique<World>(WorldSettings{timestep, timestep, 10.0, Vec3(0, -9.81, 0), 1});
  Instance<System> s(new render::PoseSystem(loadModelFile(kModel)), InstanceDeleter{});
  s->setIdentity("ref", "pose");
  w->add(std::move(s));
  Instance<Actuator> a(new Spring, InstanceDeleter{});
  a->setIdentity("spring", "spring");
  a->setParams(Params::check(YAML::Load("{}"), kSpringParams, "test.yaml", "actuators[0]"));
  w->add(std::move(a));
  w->init();
  return w;
}

}  // namespace

TEST_CASE("the console runs commands, shows refusals and never throws", "[apps][viewer]") {
  auto w = testWorld();
  Console c(*w);
  w->onLog = [&](const LogEntry& e) { c.addLog(e); };
  CHECK(c.submit("set spring.stiffness 10"));
  CHECK(w->actuators()[0]->params().getDouble("stiffness") == Approx(10));
  CHECK_FALSE(c.submit("set spring.stiffness -3"));
  CHECK(w->actuators()[0]->params().getDouble("stiffness") == Approx(10));
  CHECK(c.lines().back().kind == Console::Line::Kind::Error);
  CHECK_FALSE(c.submit("jump 3"));
  CHECK_THAT(c.lines().back().text, Catch::Contains("unknown command 'jump'"));
  CHECK_FALSE(c.submit("push \"unclosed"));
  CHECK(c.submit("help"));
  CHECK_THAT(c.lines().back().text, Catch::Contains("commands:") && Catch::Contains("set TARGET"));
  // The typed line is shown once, not again as its log entry.
  size_t echoes = 0;
  for (const auto& l : c.lines()) echoes += l.text.find("help") != std::string::npos && l.kind == Console::Line::Kind::Input;
  CHECK(echoes == 1);
  CHECK_FALSE(c.submit("   "));
}

TEST_CASE("console history walks up and down", "[apps][viewer]") {
  auto w = testWorld();
  Console c(*w);
  c.submit("pause");
  c.submit("play");
  c.submit("play");  // repeated lines are kept once
  c.submit("help pause");
  CHECK(c.history().size() == 3);
  CHECK(c.historyUp() == "help pause");
  CHECK(c.historyUp() == "play");
  CHECK(c.historyUp() == "pause");
  CHECK(c.historyUp() == "pause");
  CHECK(c.historyDown() == "play");
  CHECK(c.historyDown() == "help pause");
  CHECK(c.historyDown() == "");
  // Quiet submissions (mouse pushes) stay out of the history.
  c.submit("pause", false);
  CHECK(c.history().size() == 3);
}

TEST_CASE("tab completion knows verbs, parameters and bodies", "[apps][viewer]") {
  auto w = testWorld();
  Console c(*w);
  std::vector<std::string> candidates;
  CHECK(c.complete("he", &candidates) == "help ");
  CHECK(c.complete("p", &candidates) == "p");
  CHECK(candidates == std::vector<std::string>{"pause", "play"});
  CHECK(c.complete("pa") == "pause ");
  CHECK(c.complete("set spr", &candidates) == "set spring.");
  CHECK(candidates.size() == 2);
  CHECK(c.complete("set spring.st") == "set spring.stiffness ");
  CHECK(c.complete("push hea") == "push head ");
  CHECK(c.complete("push ref.foot", &candidates) == "push ref.foot_");
  CHECK(candidates.size() == 2);
  CHECK(c.complete("help se") == "help set ");
  CHECK(c.complete("xyz") == "xyz");
}

TEST_CASE("playback steps at a speed, pauses, resets and rewinds", "[apps][viewer]") {
  auto w = testWorld(0.01);
  PlaybackSettings settings;
  settings.snapshotInterval = 0.05;
  settings.maxWallPerFrame = 10.0;
  Playback p(*w, settings);
  int seen = 0;
  p.onStep = [&] { ++seen; };
  CHECK(p.advance(0.1) == 10);
  CHECK(w->time() == Approx(0.1));
  p.speed = 0.5;  // slow motion
  CHECK(p.advance(0.1) == 5);
  p.speed = 4.0;  // speed-up
  CHECK(p.advance(0.1) == 40);
  CHECK(seen == 55);
  CHECK(w->time() == Approx(0.55));
  w->paused = true;
  CHECK(p.advance(1.0) == 0);
  CHECK(p.step(3) == 3);
  CHECK(w->time() == Approx(0.58));
  // Snapshots every 0.05 s from t = 0.
  CHECK(p.snapshotCount() == 12);
  p.rewindBy(0.2);
  CHECK(w->time() == Approx(0.35));
  CHECK(w->stepCount() == 35);
  CHECK(p.snapshotCount() == 8);
  p.rewindTo(2);
  CHECK(w->time() == Approx(0.1));
  p.reset();
  CHECK(w->time() == 0.0);
  CHECK(p.snapshotCount() == 1);
}

TEST_CASE("a mouse push pulls with a force growing with the drag", "[apps][viewer]") {
  PushSettings s;
  CHECK((pushForce(Vec3(0, 1, 0), Vec3(0.5, 1, 0), s) - Vec3(300, 0, 0)).norm() < 1e-9);
  CHECK(pushForce(Vec3::Zero(), Vec3(10, 0, 0), s).norm() == Approx(s.maxForceN));
  // The command fits the push verb's signature: push BODY FX FY FZ SECONDS [X Y Z].
  CommandRegistry reg;
  reg.add({"push",
           {{"body", ArgType::Word}, {"fx", ArgType::Number}, {"fy", ArgType::Number}, {"fz", ArgType::Number},
            {"seconds", ArgType::Number}, {"x", ArgType::Number, true}, {"y", ArgType::Number, true},
            {"z", ArgType::Number, true}},
           "push", "", {}});
  const Command c = reg.parse(pushCommand("robot", "thorax", Vec3(300, -20.5, 0), 0.05, Vec3(0.1, 0.2, 0)));
  CHECK(c.word(0) == "robot.thorax");
  CHECK(c.number(1) == Approx(300));
  CHECK(c.number(2) == Approx(-20.5));
  CHECK(c.number(4) == Approx(0.05));
  CHECK(c.number(6) == Approx(0.2));
  // The drag plane faces the camera through the grabbed point.
  render::Camera cam;
  const render::Ray r = cam.rayThrough(10, 10, 100, 100);
  const Vec3 p = pointOnDragPlane(cam, r, 2.0);
  CHECK((p - cam.eye()).dot((cam.target - cam.eye()).normalized()) == Approx(2.0));
}
