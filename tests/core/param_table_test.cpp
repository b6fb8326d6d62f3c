// Parameters declared once: the table's decls, defaults and reading of checked values.
#include "stuntman/param_table.hpp"

#include <catch2/catch.hpp>

using namespace stuntman;

namespace {

struct Settings {
  double reach;
  int count;
  bool tuck;
  std::string joint;
  std::vector<std::string> arms;
  std::vector<double> pose;
  YAML::Node relaxed;
};

constexpr auto kTable = makeParamTable<Settings>({
    {"reach", &Settings::reach, "1.6", "rad", 0.0, 3.1, "shoulder flexion"},
    {"count", &Settings::count, "3", "", 0, 10, "how many"},
    {"tuck", &Settings::tuck, "true", "chin to the chest"},
    {"joint", &Settings::joint, "waist", "the bending joint"},
    {"arms", &Settings::arms, "[shoulder_l, elbow_l]", "the arm joints"},
    {"pose", &Settings::pose, "[0.1, 0.2]", "rad", "a pose"},
    {"relaxed", &Settings::relaxed, "{knee: 0.3}", "rad", "a pose as a mapping"},
});

// A shared stage's settings, declared by each controller under its own names: the controller's
// settings derive from the stage's, and its table names the stage's fields.
struct StageSettings {
  double over;
  bool loadShare;
};
struct ControllerSettings : StageSettings {
  double trace;
};
constexpr auto kStaged = makeParamTable<ControllerSettings>({
    {"close_over", &ControllerSettings::over, "-0.1", "m", -0.3, 0.3, "pelvis ahead of the front ankle"},
    {"trace", &ControllerSettings::trace, "0", "s", 0.0, 10.0, "log every this many s"},
    {"load_share", &ControllerSettings::loadShare, "true", "torque shared by the feet's loads"},
});

constexpr auto kMore = makeParamTable<Settings>({{"count", &Settings::count, "3", "", 0, 10, "how many"}});

}  // namespace

TEST_CASE("param table: one declaration gives the decl, the default and the field", "[params]") {
  static_assert(kTable.size() == 7);
  CHECK(std::string(kTable.decls[0].name) == "reach");
  CHECK(kTable.decls[0].type == STUNTMAN_PARAM_DOUBLE);
  CHECK(kTable.decls[1].type == STUNTMAN_PARAM_INT);
  CHECK(kTable.decls[2].type == STUNTMAN_PARAM_BOOL);
  CHECK(kTable.decls[3].type == STUNTMAN_PARAM_STRING);
  CHECK(kTable.decls[4].type == STUNTMAN_PARAM_STRING_LIST);
  CHECK(kTable.decls[5].type == STUNTMAN_PARAM_DOUBLE_LIST);
  CHECK(kTable.decls[6].type == STUNTMAN_PARAM_NODE);
  CHECK(std::string(kTable.decls[6].units) == "rad");
  CHECK(kTable.decls[0].maxValue == 3.1);
  const Settings d = kTable.defaults();
  CHECK(d.reach == 1.6);
  CHECK(d.count == 3);
  CHECK(d.tuck);
  CHECK(d.joint == "waist");
  CHECK(d.arms == std::vector<std::string>{"shoulder_l", "elbow_l"});
  CHECK(d.pose == std::vector<double>{0.1, 0.2});
  REQUIRE(d.relaxed.IsMap());
  CHECK(d.relaxed["knee"].as<double>() == 0.3);
}

TEST_CASE("param table: scene values are read and checked against the one declaration", "[params]") {
  const YAML::Node node = YAML::Load("{reach: 0.5, tuck: false, relaxed: {hip: -0.2, waist: 0.1}}");
  const Settings s = kTable.read(Params::check(node, kTable.decls, "scene.yaml", "fall"));
  CHECK(s.reach == 0.5);
  CHECK_FALSE(s.tuck);
  CHECK(s.count == 3);
  REQUIRE(s.relaxed.IsMap());
  CHECK(s.relaxed.size() == 2);
  CHECK(s.relaxed["hip"].as<double>() == -0.2);
  CHECK_THROWS_WITH(Params::check(YAML::Load("{reach: 4}"), kTable.decls, "scene.yaml", "fall"),
                    Catch::Contains("reach"));
  CHECK_THROWS_WITH(Params::check(YAML::Load("{tuck: 2}"), kTable.decls, "scene.yaml", "fall"),
                    Catch::Contains("tuck"));
  const auto joined = joinParamTables(kTable, kMore);
  CHECK(joined.size() == 8);
  CHECK(std::string(joined.decls[7].name) == "count");
}

TEST_CASE("param table: a shared stage's fields declared under a controller's own names", "[params]") {
  CHECK(std::string(kStaged.decls[0].name) == "close_over");
  CHECK(kStaged.decls[2].type == STUNTMAN_PARAM_BOOL);
  const ControllerSettings d = kStaged.defaults();
  CHECK(d.over == -0.1);
  CHECK(d.loadShare);
  const ControllerSettings s =
      kStaged.read(Params::check(YAML::Load("{close_over: 0.2, load_share: false}"), kStaged.decls, "scene.yaml", "c"));
  const StageSettings& stage = s;
  CHECK(stage.over == 0.2);
  CHECK_FALSE(stage.loadShare);
  CHECK(s.trace == 0.0);
}
