// Bullet peer: the code-built trees as btMultiBody (double precision), timed with Bullet's ABA.
#include "peers.hpp"

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyLink.h>
#include <benchmark/benchmark.h>

#include <memory>
#include <random>
#include <vector>

namespace stuntman::bench {

namespace {

btVector3 bt(const Vec3& v) { return btVector3(v.x(), v.y(), v.z()); }

struct State {
  std::unique_ptr<btMultiBody> mb;
  btAlignedObjectArray<btScalar> scratchR;
  btAlignedObjectArray<btVector3> scratchV;
  btAlignedObjectArray<btMatrix3x3> scratchM;
  btAlignedObjectArray<btQuaternion> worldToLocal;
  btAlignedObjectArray<btVector3> localOrigin;
  std::vector<btVector3> omega, vel;
  std::vector<double> q, v, tau;  // per link, packed by Bullet's position/velocity offsets
  std::vector<btVector3> gravityForce;
  btTransform baseTransform;
  int flip = 0;  // alternate two configurations, as every case does
};

// Bullet's link frames sit at the centres of mass with diagonal inertia: the code-built trees
// have diagonal inertias in body axes, so the body axes serve.
std::shared_ptr<State> build(const ModelDescription& d) {
  auto s = std::make_shared<State>();
  const BodyDescription& root = d.bodies[0];
  const bool floating = d.joints[0].type == JointType::Free;
  // A floating root is Bullet's base; any other root hangs from a fixed base at the origin.
  const int firstLink = floating ? 1 : 0;
  const int nLinks = static_cast<int>(d.bodies.size()) - firstLink;
  s->mb = std::make_unique<btMultiBody>(nLinks, floating ? root.mass : 0.0,
                                        floating ? bt(root.inertia.diagonal()) : btVector3(0, 0, 0), !floating, false);
  auto indexOf = [&](const std::string& name) {
    for (std::size_t k = 0; k < d.bodies.size(); ++k) {
      if (d.bodies[k].name == name) return static_cast<int>(k);
    }
    return -1;
  };
  for (int i = firstLink; i < static_cast<int>(d.bodies.size()); ++i) {
    const BodyDescription& b = d.bodies[i];
    const JointDescription& jd = d.joints[i];
    const int parentBody = indexOf(jd.parent);
    const int link = i - firstLink;
    const int parentLink = parentBody < 0 ? -1 : parentBody - firstLink;
    const Vec3 parentCom = parentBody < 0 ? Vec3::Zero() : d.bodies[parentBody].com;
    const btQuaternion rot(0, 0, 0, 1);
    const btVector3 inertia = bt(b.inertia.diagonal());
    const btVector3 parentComToPivot = bt(jd.parentPosition - parentCom);
    switch (jd.type) {
      case JointType::Revolute:
        s->mb->setupRevolute(link, b.mass, inertia, parentLink, rot, bt(jd.axes[0].normalized()), parentComToPivot,
                             bt(b.com), true);
        break;
      case JointType::Planar:
        s->mb->setupPlanar(link, b.mass, inertia, parentLink, rot, btVector3(0, 0, 1), bt(jd.parentPosition + b.com - parentCom),
                           true);
        break;
      default:  // Rot2, Rot3, Ball
        s->mb->setupSpherical(link, b.mass, inertia, parentLink, rot, parentComToPivot, bt(b.com), true);
        break;
    }
  }
  s->mb->finalizeMultiDof();
  s->mb->setHasSelfCollision(false);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  s->q.resize(4 * nLinks);
  s->v.resize(3 * nLinks);
  s->tau.resize(3 * nLinks);
  for (int l = 0; l < nLinks; ++l) {
    const btMultibodyLink& link = s->mb->getLink(l);
    if (link.m_jointType == btMultibodyLink::eSpherical) {
      btQuaternion qr(btVector3(u(rng), u(rng), u(rng)).normalized(), u(rng));
      s->q[4 * l] = qr.x();
      s->q[4 * l + 1] = qr.y();
      s->q[4 * l + 2] = qr.z();
      s->q[4 * l + 3] = qr.w();
    } else {
      for (int k = 0; k < 4; ++k) s->q[4 * l + k] = u(rng);
    }
    for (int k = 0; k < 3; ++k) {
      s->v[3 * l + k] = u(rng);
      s->tau[3 * l + k] = 10.0 * u(rng);
    }
    s->gravityForce.push_back(btVector3(0, -9.81 * link.m_mass, 0));
  }
  s->omega.resize(nLinks + 1);
  s->vel.resize(nLinks + 1);
  s->baseTransform.setIdentity();
  s->baseTransform.setOrigin(btVector3(0.1, 1.0, -0.2));
  s->baseTransform.setRotation(btQuaternion(btVector3(0.3, 1, 0.2).normalized(), 0.4));
  return s;
}

void setState(State& s) {
  btMultiBody& mb = *s.mb;
  s.flip ^= 1;
  btTransform T = s.baseTransform;
  T.setOrigin(T.getOrigin() + btVector3(1e-3 * s.flip, 0, 0));
  mb.setBaseWorldTransform(T);
  mb.setBaseOmega(btVector3(0.1, -0.2, 0.3));
  mb.setBaseVel(btVector3(0.5, 0.0, -0.1));
  for (int l = 0; l < mb.getNumLinks(); ++l) {
    s.q[4 * l] += s.flip ? 1e-3 : -1e-3;
    mb.setJointPosMultiDof(l, &s.q[4 * l]);
    mb.setJointVelMultiDof(l, &s.v[3 * l]);
  }
}

}  // namespace

void registerBullet(const std::string& tree, const ModelDescription& description) {
  auto s = build(description);
  // Bullet's ABA takes gravity as link forces, as btMultiBodyDynamicsWorld applies it.
  bestOf(benchmark::RegisterBenchmark(("aba/" + tree + "/bullet").c_str(), [s](benchmark::State& st) {
    btMultiBody& mb = *s->mb;
    for (auto _ : st) {
      setState(*s);
      mb.clearForcesAndTorques();
      mb.addBaseForce(btVector3(0, -9.81 * mb.getBaseMass(), 0));
      for (int l = 0; l < mb.getNumLinks(); ++l) {
        mb.addLinkForce(l, s->gravityForce[l]);
        mb.addJointTorqueMultiDof(l, &s->tau[3 * l]);
      }
      mb.computeAccelerationsArticulatedBodyAlgorithmMultiDof(1e-3, s->scratchR, s->scratchV, s->scratchM, false,
                                                             false, false);
      benchmark::DoNotOptimize(mb.getVelocityVector());
    }
  }));
  bestOf(benchmark::RegisterBenchmark(("fk/" + tree + "/bullet").c_str(), [s](benchmark::State& st) {
    btMultiBody& mb = *s->mb;
    for (auto _ : st) {
      setState(*s);
      mb.forwardKinematics(s->worldToLocal, s->localOrigin);
      mb.compTreeLinkVelocities(s->omega.data(), s->vel.data());
      benchmark::DoNotOptimize(s->localOrigin[0]);
      benchmark::DoNotOptimize(s->vel.data());
    }
  }));
}

}  // namespace stuntman::bench
