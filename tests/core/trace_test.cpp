// The throttled trace: one line per period of world time, none when off.
#include "stuntman/trace.hpp"

#include <catch2/catch.hpp>

using namespace stuntman;

TEST_CASE("trace: at most one line per period, formatted, under 'trace'", "[controller]") {
  World world;
  Trace trace;
  trace.start(0.1);
  for (int i = 0; i <= 25; ++i) trace(world, "fall", i * 0.01, "t %.2f", i * 0.01);
  int lines = 0;
  for (const LogEntry& e : world.logEntries())
    if (e.category == "trace" && e.source == "fall") ++lines;
  CHECK(lines == 3);  // at 0.00, 0.10 and 0.20 s
  CHECK(world.logEntries().front().text == "t 0.00");
  Trace off;
  off.start(0.0);
  off(world, "fall", 1.0, "never");
  CHECK(world.logEntries().back().text != "never");
}
