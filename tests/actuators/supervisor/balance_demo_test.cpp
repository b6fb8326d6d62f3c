// The balance demo (assets/scenes/balance_demo.yaml): the robot on the ground under the supervisor
// with the balance and default controllers, two pushes and two goals. Tested by its outcome: the
// balance controller takes over once the feet touch and holds the robot upright and quiet for
// 10 s, and the log and the timeline show the bids and transitions.
#include "stuntman/scene.hpp"
#include "stuntman/sensors.hpp"

#include <catch2/catch.hpp>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>

using namespace stuntman;

TEST_CASE("balance demo: the balance controller holds the robot upright for 10 s", "[supervisor][scene]") {
  const std::string scene = std::string(STUNTMAN_SOURCE_DIR) + "/assets/scenes/balance_demo.yaml";
  Registry registry;
  loadScenePlugins(registry, scene);
  std::unique_ptr<World> w = loadScene(scene, registry);
  System& robot = *w->findSystem("robot");
  SensorState sensors(SensorConfig::fromModel(*robot.model()));

  // Sample the stance every 0.1 s.
  double minUp = 1.0, maxSpeed = 0.0, maxSpeedQuiet = 0.0, minHeight = 1e9;
  const double comHeight0 = [&] {
    sensors.update(*w, robot, 0.0);
    return sensors.sensors().com.y();
  }();
  while (w->time() < 10.0 - 1e-9) {
    REQUIRE(w->runUntil(w->time() + 0.1) == StepStatus::Ok);
    sensors.update(*w, robot, w->time());
    const Sensors& s = sensors.sensors();
    minUp = std::min(minUp, s.up.y());
    maxSpeed = std::max(maxSpeed, s.comSpeed);
    minHeight = std::min(minHeight, s.com.y());
    // Away from the pushes (2.0–2.2 s, 5.5–5.7 s) and their first second of recovery.
    const double t = w->time();
    const bool quiet = t > 1.0 && !(t > 2.0 && t < 3.5) && !(t > 5.5 && t < 7.0);
    if (quiet) maxSpeedQuiet = std::max(maxSpeedQuiet, s.comSpeed);
  }
  sensors.update(*w, robot, w->time());
  const Sensors& end = sensors.sensors();
  INFO("min up.y " << minUp << ", max COM speed " << maxSpeed << " (quiet " << maxSpeedQuiet << "), min COM height "
                   << minHeight << " of " << comHeight0);
  CHECK(minUp > 0.98);                         // the pelvis never leans more than ~11°
  CHECK(minHeight > comHeight0 - 0.05);        // no crouch, no fall
  CHECK(maxSpeed < 0.3);                       // the pushes stay within the balance's P and E
  CHECK(maxSpeedQuiet < 0.05);                 // quiet stance: the post-condition speed
  CHECK(end.comInSupport);
  CHECK(end.ground[static_cast<int>(BodyGroup::Feet)].active);

  // The log: the default holds until the feet touch, then balance wins and keeps control.
  std::vector<std::string> transitions, bids;
  for (const LogEntry& e : w->logEntries()) {
    if (e.category == "transition") transitions.push_back(e.text);
    if (e.category == "bid") bids.push_back(e.text);
  }
  REQUIRE(transitions.size() >= 2);
  CHECK_THAT(transitions[0], Catch::StartsWith("none -> default"));
  CHECK_THAT(transitions[1], Catch::StartsWith("default -> balance"));
  size_t toBalance = 0, fromBalance = 0;
  for (const auto& t : transitions) {
    toBalance += t.find("-> balance") != std::string::npos;
    fromBalance += t.rfind("balance ->", 0) == 0;
  }
  CHECK(toBalance == 1);
  CHECK(fromBalance == 0);
  // The goal `stand` makes balance bid above 10 (§5.1).
  CHECK(std::any_of(bids.begin(), bids.end(), [](const std::string& b) {
    return b.find("goal stand; bids: balance 15") != std::string::npos;
  }));

  // The timeline file.
  const std::string json = std::string(STUNTMAN_BINARY_DIR) + "/balance_demo_timeline.json";
  w->execute("timeline " + json);
  const YAML::Node sup = YAML::LoadFile(json)["supervisors"][0];
  CHECK(sup["transitions"].size() == transitions.size());
  CHECK(sup["transitions"][sup["transitions"].size() - 1]["to"].as<std::string>() == "balance");
}
