#include "stuntman/viewer/playback.hpp"

#include <chrono>
#include <cmath>

namespace stuntman::viewer {

Playback::Playback(World& world, PlaybackSettings settings) : world_(world), settings_(settings) {
  initial_ = world_.snapshot();
  ring_.push_back(initial_);
  nextSnapshot_ = world_.time() + settings_.snapshotInterval;
}

void Playback::afterStep() {
  if (world_.time() + 1e-12 >= nextSnapshot_) {
    ring_.push_back(world_.snapshot());
    while (ring_.size() > settings_.snapshotCapacity) ring_.pop_front();
    nextSnapshot_ = world_.time() + settings_.snapshotInterval;
  }
  if (onStep) onStep();
}

int Playback::step(int n) {
  stepping_ = true;
  int taken = 0;
  for (; taken < n; ++taken) {
    const StepStatus status = world_.step();
    afterStep();
    if (status != StepStatus::Ok && !reportedDivergence_) {
      reportedDivergence_ = true;
      world_.paused = true;
      if (onDiverged) onDiverged("a system diverged at t = " + std::to_string(world_.time()) + " s: paused (see the log)");
    }
  }
  stepping_ = false;
  return taken;
}

int Playback::advance(double wallDt) {
  if (world_.paused) {
    budget_ = 0.0;
    return 0;
  }
  const double h = world_.settings().timestep;
  budget_ += speed * std::max(0.0, wallDt);
  const auto start = std::chrono::steady_clock::now();
  int taken = 0;
  while (budget_ >= h - 1e-12 && !world_.paused) {
    taken += step(1);
    budget_ -= h;
    // Check the clock every few steps: a slow world shows slow motion rather than stalling.
    if (taken % 8 == 0 &&
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() > settings_.maxWallPerFrame) {
      budget_ = 0.0;
      break;
    }
  }
  return taken;
}

void Playback::rewindTo(size_t index) {
  if (index >= ring_.size()) return;
  world_.restore(ring_[index]);
  world_.contacts().clear();
  ring_.erase(ring_.begin() + static_cast<long>(index) + 1, ring_.end());
  nextSnapshot_ = world_.time() + settings_.snapshotInterval;
  budget_ = 0.0;
  reportedDivergence_ = false;
}

void Playback::rewindBy(double seconds) {
  const double target = world_.time() - seconds;
  size_t best = 0;
  for (size_t i = 0; i < ring_.size(); ++i)
    if (ring_[i].time <= target + 1e-9) best = i;
  rewindTo(best);
}

void Playback::reset() {
  world_.restore(initial_);
  world_.contacts().clear();
  ring_.clear();
  ring_.push_back(initial_);
  nextSnapshot_ = world_.time() + settings_.snapshotInterval;
  budget_ = 0.0;
  reportedDivergence_ = false;
}

}  // namespace stuntman::viewer
