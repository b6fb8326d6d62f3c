// Interactive time control of a World, without any UI: real-time stepping at a speed factor
// (slow motion < 1 < speed-up), single steps, reset to the start, and rewind through a ring buffer
// of snapshots taken at a fixed interval of simulated time.
//
// Rewinding restores the systems' states and the clock (World::restore); actuators keep their own
// internal state (an active push, a controller's phase) — as the core's snapshots define it.
#pragma once

#include "stuntman/world.hpp"

#include <deque>
#include <functional>

namespace stuntman::viewer {

struct PlaybackSettings {
  double snapshotInterval = 1.0 / 30.0;  // s of simulated time between snapshots
  size_t snapshotCapacity = 900;         // the ring holds this many (30 s at the default interval)
  double maxWallPerFrame = 0.05;         // s of wall time spent stepping per frame, at most
};

class Playback {
 public:
  explicit Playback(World& world, PlaybackSettings settings = {});

  // Advances by speed × wallDt of simulated time unless the world is paused. Stops early (and
  // drops the rest) when stepping costs more than maxWallPerFrame: the picture slows down
  // instead of freezing. Returns the number of steps taken.
  int advance(double wallDt);
  // n steps now, paused or not (the `step N` verb, the Step button).
  int step(int n = 1);
  // Back to the first snapshot (the state at load).
  void reset();
  // Restore snapshot i of the ring (0 = oldest); later snapshots are dropped when stepping resumes.
  void rewindTo(size_t index);
  // Restore the snapshot nearest `seconds` before the current time.
  void rewindBy(double seconds);

  size_t snapshotCount() const { return ring_.size(); }
  double snapshotTime(size_t index) const { return ring_.at(index).time; }
  double speed = 1.0;  // simulated seconds per wall second
  bool stepping() const { return stepping_; }
  // After every world step (plots, recording).
  std::function<void()> onStep;
  // When the world diverges; once per divergence.
  std::function<void(const std::string&)> onDiverged;

 private:
  void afterStep();
  World& world_;
  PlaybackSettings settings_;
  WorldSnapshot initial_;
  std::deque<WorldSnapshot> ring_;
  double budget_ = 0.0;
  double nextSnapshot_ = 0.0;
  bool stepping_ = false;
  bool reportedDivergence_ = false;
};

}  // namespace stuntman::viewer
