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

// Pinocchio: pinocchio::Model with every DOF a revolute joint ("pinocchio", and "pin_world" for
// aba in Convention::WORLD) and with Rot3 as JointModelSpherical, Rot2 as JointModelUniversal
// ("pin_sph").
void registerPinocchio(const std::string& tree, const ModelDescription& description);

// MuJoCo: the tree as an MJCF model; "rk4_step" is mj_step with the RK4 integrator and contact
// off; "contact_step" (free-rooted trees) is mj_step with the Euler integrator, the skeleton
// standing on a floor plane with sphere geoms at the heels and toes.
void registerMujoco(const std::string& tree, const ModelDescription& description);

// The foot contact points shared by our contact step and MuJoCo's: heel and toe of each foot,
// in the foot body's frame (m), and the standing root height that puts them on y = 0.
struct FootPoint {
  std::string body;
  Vec3 position;
};
std::vector<FootPoint> footPoints(const ModelDescription& description);
double standingRootHeight(const ModelDescription& description);

}  // namespace stuntman::bench
