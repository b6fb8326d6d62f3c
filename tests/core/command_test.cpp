#include "stuntman/command.hpp"
#include "stuntman/world.hpp"

#include <catch2/catch.hpp>

using namespace stuntman;

TEST_CASE("command lines split into words, with quotes and comments", "[core][command]") {
  CHECK(splitCommandLine("walk 5") == std::vector<std::string>{"walk", "5"});
  CHECK(splitCommandLine("  push  pelvis 0 0 300 0.1 ") ==
        std::vector<std::string>{"push", "pelvis", "0", "0", "300", "0.1"});
  CHECK(splitCommandLine("say \"hello world\" # comment") == std::vector<std::string>{"say", "hello world"});
  CHECK_THROWS_AS(splitCommandLine("say \"oops"), CommandError);
}

TEST_CASE("registered verbs check their arguments", "[core][command]") {
  CommandRegistry r;
  int walked = -1;
  r.add({"walk", {{"steps", ArgType::Integer}}, "walk N steps", "walker", [&](World&, const Command& c) {
           walked = static_cast<int>(c.integer(0));
         }});
  r.add({"push", {{"body", ArgType::Word}, {"fx", ArgType::Number}, {"fy", ArgType::Number}, {"fz", ArgType::Number},
                  {"seconds", ArgType::Number}, {"x", ArgType::Number, true}},
         "push a body", "", {}});
  const Command c = r.parse("walk 5");
  CHECK(c.integer(0) == 5);
  CHECK(r.parse("push pelvis 0 0 300 0.1").number(3) == Approx(300));
  CHECK_THROWS_WITH(r.parse("walk five"), Catch::Contains("must be a whole number") && Catch::Contains("'five'"));
  CHECK_THROWS_WITH(r.parse("walk"), Catch::Contains("takes 1 argument") && Catch::Contains("usage: walk STEPS"));
  CHECK_THROWS_WITH(r.parse("wlak 5"), Catch::Contains("unknown command 'wlak'") && Catch::Contains("did you mean 'walk'"));
  CHECK_THROWS_WITH(r.parse("push pelvis 0 0"), Catch::Contains("takes 5 to 6 arguments"));
  CHECK_THROWS_AS(r.add({"walk", {}, "again", "other", {}}), CommandError);
  CHECK(r.complete("w") == std::vector<std::string>{"walk"});
  CHECK_THAT(r.helpText(), Catch::Contains("push BODY FX FY FZ SECONDS [X]"));
  r.remove("walker");
  CHECK(r.find("walk") == nullptr);
}

TEST_CASE("the world runs commands and refuses bad ones without changing anything", "[core][command]") {
  World w;
  double got = 0;
  w.commands().add({"dive", {{"angle", ArgType::Number, true}}, "dive", "", [&](World&, const Command& c) {
                      got = c.has(0) ? c.number(0) : 45;
                    }});
  w.execute("dive 30");
  CHECK(got == Approx(30));
  CHECK_THROWS_AS(w.execute("dive steep"), CommandError);
  CHECK(got == Approx(30));
  CHECK_THROWS_AS(w.execute("fly"), CommandError);
  w.execute("help");
  CHECK_THAT(w.logEntries().back().text, Catch::Contains("dive [ANGLE]") && Catch::Contains("set TARGET VALUE..."));
  w.execute("pause");
  CHECK(w.paused);
}
