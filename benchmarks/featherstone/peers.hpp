// Peer engines timed in the same run as ours: each registers Google Benchmark cases named
// "<algorithm>/<tree>/<peer>" for the trees it can build from a ModelDescription.
#pragma once

#include "stuntman/model_description.hpp"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <string>
#include <vector>

namespace stuntman::bench {

// Every case runs several repetitions in µs, of which the fastest is reported ("min"): others'
// builds share the machine, and the minimum is the least disturbed estimate.
inline benchmark::internal::Benchmark* bestOf(benchmark::internal::Benchmark* b) {
  return b->Unit(benchmark::kMicrosecond)
      ->Repetitions(7)
      ->ReportAggregatesOnly(true)
      ->ComputeStatistics("min", [](const std::vector<double>& v) { return *std::min_element(v.begin(), v.end()); });
}

// DART: dart::dynamics::Skeleton (FreeJoint, PlanarJoint, RevoluteJoint, BallJoint for Rot3,
// UniversalJoint for Rot2: the same DOFs).
void registerDart(const std::string& tree, const ModelDescription& description);

// Bullet: btMultiBody in double precision (floating or fixed base; setupPlanar for the planar
// root, setupSpherical for Rot3 and, lacking a 2-DOF joint, for Rot2: 41 DOF on the skeleton).
void registerBullet(const std::string& tree, const ModelDescription& description);

}  // namespace stuntman::bench
