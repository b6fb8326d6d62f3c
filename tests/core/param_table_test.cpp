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
};

constexpr auto kTable = makeParamTable<Settings>({
    {"reach", &Settings::reach, "1.6", "rad", 0.0, 3.1, "shoulder flexion"},
    {"count", &Settings::count, "3", "", 0, 10, "how many"},
    {"tuck", &Settings::tuck, "true", "chin to the chest"},
    {"joint", &Settings::joint, "waist", "the bending joint"},
    {"arms", &Settings::arms, "[shoulder_l, elbow_l]", "the arm joints"},
    {"pose", &Settings::pose, "[0.1, 0.2]", "rad", "a pose"},
});

constexpr auto kMore = makeParamTable<Settings>({{"count", &Settings::count, "3", "", 0, 10, "how many"}});

}  // namespace

TEST_CASE("param table: one declaration gives the decl, the default and the field", "[params]") {
  static_assert(kTable.size() == 6);
  CHECK(std::string(kTable.decls[0].name) == "reach");
  CHECK(kTable.decls[0].type == STUNTMAN_PARAM_DOUBLE);
  CHECK(kTable.decls[1].type == STUNTMAN_PARAM_INT);
  CHECK(kTable.decls[2].type == STUNTMAN_PARAM_BOOL);
  CHECK(kTable.decls[3].type == STUNTMAN_PARAM_STRING);
  CHECK(kTable.decls[4].type == STUNTMAN_PARAM_STRING_LIST);
  CHECK(kTable.decls[5].type == STUNTMAN_PARAM_DOUBLE_LIST);
  CHECK(kTable.decls[0].maxValue == 3.1);
  const Settings d = kTable.defaults();
  CHECK(d.reach == 1.6);
  CHECK(d.count == 3);
  CHECK(d.tuck);
  CHECK(d.joint == "waist");
  CHECK(d.arms == std::vector<std::string>{"shoulder_l", "elbow_l"});
  CHECK(d.pose == std::vector<double>{0.1, 0.2});
}

TEST_CASE("param table: scene values are read and checked against the one declaration", "[params]") {
  const YAML::Node node = YAML::Load("{reach: 0.5, tuck: false}");
  const Settings s = kTable.read(Params::check(node, kTable.decls, "scene.yaml", "fall"));
  CHECK(s.reach == 0.5);
  CHECK_FALSE(s.tuck);
  CHECK(s.count == 3);
  CHECK_THROWS_WITH(Params::check(YAML::Load("{reach: 4}"), kTable.decls, "scene.yaml", "fall"),
                    Catch::Contains("reach"));
  CHECK_THROWS_WITH(Params::check(YAML::Load("{tuck: 2}"), kTable.decls, "scene.yaml", "fall"),
                    Catch::Contains("tuck"));
  const auto joined = joinParamTables(kTable, kMore);
  CHECK(joined.size() == 7);
  CHECK(std::string(joined.decls[6].name) == "count");
}
