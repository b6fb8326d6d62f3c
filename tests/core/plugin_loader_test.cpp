// The loader against real shared libraries: the testing plugins and each deliberately broken one.
#include "stuntman/plugin_loader.hpp"
#include "stuntman/plugin_abi.h"

#include <catch2/catch.hpp>

#include <filesystem>
#include <string>

using namespace stuntman;

namespace {
const std::string kBroken = std::string(STUNTMAN_PLUGIN_BUILD_DIR) + "/broken/";
const std::string kTesting = std::string(STUNTMAN_TEST_PLUGIN_DIR) + "/libstuntman_testing.so";

std::string refusalOf(const std::string& file) {
  Registry r;
  CHECK_FALSE(r.loadLibrary(kBroken + file));
  REQUIRE(r.refusals().size() == 1);
  CHECK(r.refusals()[0].path == kBroken + file);
  CHECK(r.all().empty());
  return r.refusals()[0].reason;
}
}  // namespace

TEST_CASE("a good plugin loads and registers its types", "[core][loader]") {
  Registry r;
  REQUIRE(r.loadLibrary(kTesting));
  CHECK(r.refusals().empty());
  REQUIRE(r.find(Kind::System, "point_mass"));
  CHECK(r.find(Kind::System, "point_mass")->params.size() == 3);  // mass, height, fail
  CHECK(r.find(Kind::Simulator, "point_mass_rk4"));
  CHECK(r.find(Kind::Actuator, "recorder"));
  CHECK_FALSE(r.find(Kind::Actuator, "point_mass"));  // (kind, name): same name, other kind is absent
  CHECK(r.libraries().size() == 1);
  CHECK(std::string(r.libraries()[0]->info().pluginName) == "stuntman-testing");
  // Loading the same file again is not a duplicate.
  CHECK(r.loadLibrary(kTesting));
  CHECK(r.libraries().size() == 1);
}

TEST_CASE("each broken plugin is refused with its own reason", "[core][loader]") {
  CHECK_THAT(refusalOf("libbroken_not_a_library.so"), Catch::Contains("not a shared library"));
  CHECK_THAT(refusalOf("libbroken_no_entry_symbol.so"), Catch::Contains("no entry symbol 'stuntman_plugin_entry'"));
  CHECK_THAT(refusalOf("libbroken_api_version.so"),
             Catch::Contains("plugin API version 999") &&
                 Catch::Contains("this Stuntman has version " + std::to_string(STUNTMAN_PLUGIN_API_VERSION)));
  CHECK_THAT(refusalOf("libbroken_struct_size.so"),
             Catch::Contains("struct size mismatch: stuntman::Actuator"));
  const std::string unresolved = refusalOf("libbroken_unresolved_dependency.so");
  CHECK_THAT(unresolved, Catch::Contains("unresolved dependency") &&
                             Catch::Contains("undefined symbol: stuntman_function_nobody_defines"));
}

TEST_CASE("a duplicate type name refuses the second library, naming both", "[core][loader]") {
  Registry r;
  REQUIRE(r.loadLibrary(kBroken + "libbroken_create_throws.so"));
  CHECK_FALSE(r.loadLibrary(kBroken + "libbroken_duplicate_type.so"));
  REQUIRE(r.refusals().size() == 1);
  CHECK_THAT(r.refusals()[0].reason, Catch::Contains("duplicate type name: actuator 'throwing_actuator'") &&
                                         Catch::Contains("libbroken_create_throws.so"));
}

TEST_CASE("a create that throws or returns null fails cleanly with the text", "[core][loader]") {
  Registry r;
  r.loadLibrary(kBroken + "libbroken_create_throws.so");
  r.loadLibrary(kBroken + "libbroken_create_null.so");
  CHECK_THROWS_WITH(r.create(Kind::Actuator, "throwing_actuator"),
                    Catch::Contains("libbroken_create_throws.so") &&
                        Catch::Contains("this actuator always throws in its constructor"));
  CHECK_THROWS_WITH(r.create(Kind::Actuator, "null_actuator"), Catch::Contains("create returned null"));
  CHECK_THROWS_WITH(r.create(Kind::Actuator, "nonexistent"), Catch::Contains("no actuator type 'nonexistent'"));
}

TEST_CASE("an instance keeps its library loaded after the registry is gone", "[core][loader]") {
  Instance<Object> instance;
  {
    Registry r;
    REQUIRE(r.loadLibrary(kTesting));
    instance = r.create(Kind::Actuator, "spring");
  }
  // The vtable lives in the plugin: calling through it proves the library is still mapped.
  CHECK(instance->kind() == Kind::Actuator);
  instance.reset();
}

TEST_CASE("folders load in order and keep every refusal", "[core][loader]") {
  Registry r;
  r.loadFolders({STUNTMAN_TEST_PLUGIN_DIR, kBroken, "/nonexistent/folder"});
  CHECK(r.find(Kind::Actuator, "spring"));
  CHECK(r.find(Kind::Actuator, "throwing_actuator"));
  CHECK(r.searchedFolders().size() == 2);
  CHECK(r.refusals().size() == 6);  // all broken ones but create_throws and create_null, which load
}
