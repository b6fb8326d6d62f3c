#include "stuntman/params.hpp"

#include <catch2/catch.hpp>

using namespace stuntman;

namespace {
const ParamDecl kDecls[] = {
    {"friction", STUNTMAN_PARAM_DOUBLE, "0.6", "", 0.0, 5.0, "Coulomb coefficient"},
    {"count", STUNTMAN_PARAM_INT, "3", "", 1, 10, "how many"},
    {"enabled", STUNTMAN_PARAM_BOOL, "true", "", 1, 0, "on or off"},
    {"offset", STUNTMAN_PARAM_VEC3, "[0, 0, 0]", "m", 1, 0, "an offset"},
    {"model", STUNTMAN_PARAM_PATH, nullptr, "", 1, 0, "a required file"},
};
Params check(const std::string& yaml) { return Params::check(YAML::Load(yaml), kDecls, "/scenes/a.yaml", "actuators[0]"); }
}  // namespace

TEST_CASE("parameters take defaults and typed values", "[core][params]") {
  const Params p = check("model: robot.yaml\ncount: 5");
  CHECK(p.getDouble("friction") == Approx(0.6));
  CHECK(p.getInt("count") == 5);
  CHECK(p.getBool("enabled"));
  CHECK(p.getVec3("offset") == Vec3::Zero());
  CHECK(p.getPath("model") == "/scenes/robot.yaml");
}

TEST_CASE("parameter errors name the line, the key path, what was expected and found", "[core][params]") {
  SECTION("unknown key with a suggestion") {
    try {
      check("model: m.yaml\nfricton: 0.5");
      FAIL("no error");
    } catch (const SceneError& e) {
      CHECK(e.where().line == 2);
      CHECK(e.where().keyPath == "actuators[0].fricton");
      CHECK_THAT(e.what(), Catch::Contains("did you mean 'friction'?"));
    }
  }
  SECTION("wrong type") {
    CHECK_THROWS_WITH(check("model: m.yaml\ncount: lots"), Catch::Contains("expected a integer") && Catch::Contains("'lots'"));
    CHECK_THROWS_WITH(check("model: m.yaml\noffset: [1, 2]"), Catch::Contains("vector [x, y, z]"));
  }
  SECTION("out of range") {
    CHECK_THROWS_WITH(check("model: m.yaml\nfriction: 7"), Catch::Contains("[0, 5]") && Catch::Contains("found 7"));
  }
  SECTION("a type that takes no parameters says so") {
    CHECK_THROWS_WITH(Params::check(YAML::Load("bogus: 1"), {}, "/scenes/a.yaml", "actuators[0]"),
                      Catch::Contains("unknown key 'bogus'; this takes no parameters"));
  }
  SECTION("missing required") {
    CHECK_THROWS_WITH(check("friction: 0.5"), Catch::Contains("missing required parameter 'model'"));
  }
}

TEST_CASE("set checks a new value against the declaration", "[core][params]") {
  Params p = check("model: m.yaml");
  p.set("friction", YAML::Load("0.9"));
  CHECK(p.getDouble("friction") == Approx(0.9));
  CHECK_THROWS_WITH(p.set("friction", YAML::Load("-1")), Catch::Contains("[0, 5]"));
  CHECK_THROWS_WITH(p.set("frction", YAML::Load("1")), Catch::Contains("did you mean 'friction'"));
  CHECK(p.getDouble("friction") == Approx(0.9));
}

TEST_CASE("did-you-mean suggests only plausible typos", "[core][params]") {
  const std::vector<std::string> words = {"timestep", "duration", "gravity", "seed"};
  CHECK(closestMatch("timestpe", words) == "timestep");
  CHECK(closestMatch("gravty", words) == "gravity");
  CHECK(closestMatch("banana", words).empty());
}
