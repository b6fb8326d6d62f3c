// A throttled trace for controllers: at most one line every `period` s of world time, logged
// under the category "trace" with the controller's name (read back by `stuntman run --log`, the
// sweep's --log, and tests). Off when the period is 0; printf-style, formatted only when due.
//
//   Trace trace_;                              // a member
//   trace_.start(settings.trace);              // in start()
//   trace_(ctx.world, name(), ctx.time, "com %.3f", x);
#pragma once

#include "stuntman/world.hpp"

#include <cstdio>
#include <string>

namespace stuntman {

class Trace {
 public:
  void start(double period) { period_ = period, next_ = -1e300; }
  bool due(double time) const { return period_ > 0.0 && time >= next_; }

  template <class... Args>
  void operator()(World& world, const std::string& who, double time, const char* format, Args... args) {
    if (!due(time)) return;
    next_ = time + period_;
    char line[512];
    std::snprintf(line, sizeof line, format, args...);
    world.log("trace", who, line);
  }

 private:
  double period_ = 0.0, next_ = -1e300;
};

}  // namespace stuntman
