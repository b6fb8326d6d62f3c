// DART peer: the code-built trees as dart::dynamics::Skeleton, timed with DART's own algorithms.
#include "peers.hpp"

#include <benchmark/benchmark.h>
#include <dart/dynamics/dynamics.hpp>

#include <memory>
#include <random>
#include <vector>

namespace stuntman::bench {

namespace {

using namespace dart::dynamics;

template <class J>
BodyNode* addPair(const SkeletonPtr& skel, BodyNode* parent, typename J::Properties jp, const BodyNode::Properties& bp) {
  return parent ? parent->createChildJointAndBodyNodePair<J>(jp, bp).second
                : skel->createJointAndBodyNodePair<J>(nullptr, jp, bp).second;
}

template <class J>
typename J::Properties placed(const JointDescription& jd) {
  typename J::Properties jp;
  jp.mName = jd.name;
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = jd.parentRotation.normalized().toRotationMatrix();
  T.translation() = jd.parentPosition;
  jp.mT_ParentBodyToJoint = T;
  return jp;
}

SkeletonPtr build(const ModelDescription& d) {
  SkeletonPtr skel = Skeleton::create(d.name);
  std::vector<BodyNode*> nodes;
  for (std::size_t i = 0; i < d.bodies.size(); ++i) {
    const BodyDescription& b = d.bodies[i];
    const JointDescription& jd = d.joints[i];
    BodyNode::Properties bp;
    bp.mName = b.name;
    bp.mInertia = Inertia(b.mass, b.com, b.inertia);
    BodyNode* parent = nullptr;
    for (std::size_t k = 0; k < i; ++k) {
      if (d.bodies[k].name == jd.parent) parent = nodes[k];
    }
    BodyNode* node = nullptr;
    switch (jd.type) {
      case JointType::Fixed: node = addPair<WeldJoint>(skel, parent, placed<WeldJoint>(jd), bp); break;
      case JointType::Revolute: {
        auto jp = placed<RevoluteJoint>(jd);
        jp.mAxis = jd.axes[0].normalized();
        node = addPair<RevoluteJoint>(skel, parent, jp, bp);
        break;
      }
      case JointType::Prismatic: {
        auto jp = placed<PrismaticJoint>(jd);
        jp.mAxis = jd.axes[0].normalized();
        node = addPair<PrismaticJoint>(skel, parent, jp, bp);
        break;
      }
      case JointType::Rot2: {
        auto jp = placed<UniversalJoint>(jd);
        jp.mAxis = {jd.axes[0].normalized(), jd.axes[1].normalized()};
        node = addPair<UniversalJoint>(skel, parent, jp, bp);
        break;
      }
      case JointType::Rot3:
      case JointType::Ball: node = addPair<BallJoint>(skel, parent, placed<BallJoint>(jd), bp); break;
      case JointType::Planar: node = addPair<PlanarJoint>(skel, parent, placed<PlanarJoint>(jd), bp); break;
      case JointType::Free: node = addPair<FreeJoint>(skel, parent, placed<FreeJoint>(jd), bp); break;
    }
    nodes.push_back(node);
  }
  skel->setGravity(Eigen::Vector3d(0.0, -9.81, 0.0));
  return skel;
}

struct State {
  SkeletonPtr skel;
  Eigen::VectorXd q, v, tau, qdd;
  Eigen::VectorXd qAlt[2];  // DART skips recomputation when positions are set to equal values:
  int flip = 0;             // alternate between two configurations to defeat that cache
  const Eigen::VectorXd& nextQ() { return qAlt[flip ^= 1]; }
};

std::shared_ptr<State> makeState(const ModelDescription& d) {
  auto s = std::make_shared<State>();
  s->skel = build(d);
  const int n = static_cast<int>(s->skel->getNumDofs());
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  s->q.resize(n);
  s->v.resize(n);
  s->tau.resize(n);
  s->qdd.resize(n);
  for (int k = 0; k < n; ++k) {
    s->q[k] = u(rng);
    s->v[k] = u(rng);
    s->tau[k] = 10.0 * u(rng);
    s->qdd[k] = u(rng);
  }
  s->qAlt[0] = s->q;
  s->qAlt[1] = s->q.array() + 1e-3;
  return s;
}

}  // namespace

void registerDart(const std::string& tree, const ModelDescription& description) {
  auto s = makeState(description);
  // Every case sets the state first, so that DART's lazy caches are recomputed as ours are.
  bestOf(benchmark::RegisterBenchmark(("aba/" + tree + "/dart").c_str(), [s](benchmark::State& st) {
    for (auto _ : st) {
      s->skel->setPositions(s->nextQ());
      s->skel->setVelocities(s->v);
      s->skel->setForces(s->tau);
      s->skel->computeForwardDynamics();
      benchmark::DoNotOptimize(s->skel->getAccelerations().data());
    }
  }));
  bestOf(benchmark::RegisterBenchmark(("rnea/" + tree + "/dart").c_str(), [s](benchmark::State& st) {
    for (auto _ : st) {
      s->skel->setPositions(s->nextQ());
      s->skel->setVelocities(s->v);
      s->skel->setAccelerations(s->qdd);
      s->skel->computeInverseDynamics();
      benchmark::DoNotOptimize(s->skel->getForces().data());
    }
  }));
  bestOf(benchmark::RegisterBenchmark(("crba/" + tree + "/dart").c_str(), [s](benchmark::State& st) {
    for (auto _ : st) {
      s->skel->setPositions(s->nextQ());
      benchmark::DoNotOptimize(s->skel->getMassMatrix().data());
    }
  }));
  bestOf(benchmark::RegisterBenchmark(("fk/" + tree + "/dart").c_str(), [s](benchmark::State& st) {
    for (auto _ : st) {
      s->skel->setPositions(s->nextQ());
      s->skel->setVelocities(s->v);
      for (std::size_t i = 0; i < s->skel->getNumBodyNodes(); ++i) {
        const BodyNode* b = s->skel->getBodyNode(i);
        benchmark::DoNotOptimize(b->getWorldTransform().data());
        benchmark::DoNotOptimize(b->getSpatialVelocity().data());
      }
    }
  }));
}

}  // namespace stuntman::bench
