// Pinocchio peer: the code-built trees as pinocchio::Model, timed with pinocchio::aba, rnea, crba
// and forwardKinematics. This translation unit is compiled alone (Pinocchio's headers are heavy),
// at -O3 -march=native, header-only (without PINOCCHIO_ENABLE_TEMPLATE_INSTANTIATION, so the
// algorithms are instantiated here with the native instruction set rather than called in the
// wheel's generic x86-64 build), and with EIGEN_MAX_ALIGN_BYTES=16 EIGEN_MALLOC_ALREADY_ALIGNED=1
// (as the library's own STUNTMAN_FEATHERSTONE_AVX2 option): the Eigen types this TU shares with the
// rest of the program (ModelDescription's quaternions) keep their SSE2 layout, and Eigen's inline
// heap functions, merged across TUs by the linker, allocate and free the same way (without the
// second define the AVX-512 copy pads blocks by hand and the SSE2 copy frees them: a crash at exit).
//
// Two mappings of the same tree:
//   "pinocchio"  every DOF a revolute joint: Rot3 and Rot2 become chains of RX/RY/RZ joints at one
//                point (massless intermediate bodies), exactly our intrinsic angle parametrisation.
//   "pin_sph"    Rot3 as JointModelSpherical (quaternion) and Rot2 as JointModelUniversal: the same
//                DOF count, Pinocchio's own multi-DOF joints.
// "pin_world" is the revolute mapping with Convention::WORLD in aba (Pinocchio's world-frame
// variant; the default is LOCAL).
#include "peers.hpp"

#include <benchmark/benchmark.h>

#include <pinocchio/algorithm/aba.hpp>
#include <pinocchio/algorithm/crba.hpp>
#include <pinocchio/algorithm/joint-configuration.hpp>
#include <pinocchio/algorithm/kinematics.hpp>
#include <pinocchio/algorithm/rnea.hpp>
#include <pinocchio/multibody.hpp>

#include <memory>
#include <random>
#include <stdexcept>
#include <vector>

namespace stuntman::bench {

namespace {

namespace pin = pinocchio;

// A revolute joint about `axis`: the aligned RX/RY/RZ models when the axis is a unit axis.
pin::JointIndex addRevolute(pin::Model& m, pin::JointIndex parent, const Vec3& axis, const pin::SE3& placement,
                            const std::string& name) {
  const Vec3 a = axis.normalized();
  if (a.isApprox(Vec3::UnitX())) return m.addJoint(parent, pin::JointModelRX(), placement, name);
  if (a.isApprox(Vec3::UnitY())) return m.addJoint(parent, pin::JointModelRY(), placement, name);
  if (a.isApprox(Vec3::UnitZ())) return m.addJoint(parent, pin::JointModelRZ(), placement, name);
  return m.addJoint(parent, pin::JointModelRevoluteUnaligned(a), placement, name);
}

pin::Model build(const ModelDescription& d, bool spherical) {
  pin::Model m;
  m.gravity.linear(Vec3(0.0, -9.81, 0.0));
  std::vector<pin::JointIndex> bodyJoint(d.bodies.size(), 0);  // the Pinocchio joint carrying body i
  for (std::size_t i = 0; i < d.bodies.size(); ++i) {
    const BodyDescription& b = d.bodies[i];
    const JointDescription& jd = d.joints[i];
    const int parentBody = d.bodyIndex(jd.parent);
    const pin::JointIndex parent = parentBody < 0 ? 0 : bodyJoint[parentBody];
    const pin::SE3 placement(jd.parentRotation.normalized().toRotationMatrix(), jd.parentPosition);
    const pin::SE3 id = pin::SE3::Identity();
    pin::JointIndex j = 0;
    switch (jd.type) {
      case JointType::Free: j = m.addJoint(parent, pin::JointModelFreeFlyer(), placement, jd.name); break;
      case JointType::Planar: j = m.addJoint(parent, pin::JointModelPlanar(), placement, jd.name); break;
      case JointType::Ball: j = m.addJoint(parent, pin::JointModelSpherical(), placement, jd.name); break;
      case JointType::Revolute: j = addRevolute(m, parent, jd.axes[0], placement, jd.name); break;
      case JointType::Prismatic:
        j = m.addJoint(parent, pin::JointModelPrismaticUnaligned(jd.axes[0].normalized()), placement, jd.name);
        break;
      case JointType::Rot2:
        if (spherical) {
          j = m.addJoint(parent, pin::JointModelUniversal(jd.axes[0].normalized(), jd.axes[1].normalized()),
                         placement, jd.name);
        } else {
          j = addRevolute(m, parent, jd.axes[0], placement, jd.name + ".0");
          j = addRevolute(m, j, jd.axes[1], id, jd.name + ".1");
        }
        break;
      case JointType::Rot3:
        if (spherical) {
          j = m.addJoint(parent, pin::JointModelSpherical(), placement, jd.name);
        } else {
          j = addRevolute(m, parent, jd.axes[0], placement, jd.name + ".0");
          j = addRevolute(m, j, jd.axes[1], id, jd.name + ".1");
          j = addRevolute(m, j, jd.axes[2], id, jd.name + ".2");
        }
        break;
      case JointType::Fixed: throw std::runtime_error("peer_pinocchio: fixed joints are not mapped");
    }
    m.appendBodyToJoint(j, pin::Inertia(b.mass, b.com, b.inertia), id);
    bodyJoint[i] = j;
  }
  return m;
}

struct State {
  pin::Model model;
  std::unique_ptr<pin::Data> data;
  Eigen::VectorXd v, tau, qdd;
  Eigen::VectorXd qAlt[2];  // alternate two configurations, as every case does
  int flip = 0;
  const Eigen::VectorXd& nextQ() { return qAlt[flip ^= 1]; }
};

std::shared_ptr<State> makeState(const ModelDescription& d, bool spherical) {
  auto s = std::make_shared<State>();
  s->model = build(d, spherical);
  s->data = std::make_unique<pin::Data>(s->model);
  const int nv = s->model.nv;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  Eigen::VectorXd dq(nv);
  s->v.resize(nv);
  s->tau.resize(nv);
  s->qdd.resize(nv);
  for (int k = 0; k < nv; ++k) {
    dq[k] = u(rng);
    s->v[k] = u(rng);
    s->tau[k] = 10.0 * u(rng);
    s->qdd[k] = u(rng);
  }
  // Valid configurations (unit quaternions, cos/sin pairs) as neutral ⊕ a random tangent.
  s->qAlt[0] = pin::integrate(s->model, pin::neutral(s->model), dq);
  s->qAlt[1] = pin::integrate(s->model, s->qAlt[0], Eigen::VectorXd::Constant(nv, 1e-3));
  return s;
}

void registerCases(const std::string& tree, const std::string& peer, const std::shared_ptr<State>& s) {
  bestOf(benchmark::RegisterBenchmark(("aba/" + tree + "/" + peer).c_str(), [s](benchmark::State& st) {
    for (auto _ : st) benchmark::DoNotOptimize(pin::aba(s->model, *s->data, s->nextQ(), s->v, s->tau).data());
  }));
  bestOf(benchmark::RegisterBenchmark(("rnea/" + tree + "/" + peer).c_str(), [s](benchmark::State& st) {
    for (auto _ : st) benchmark::DoNotOptimize(pin::rnea(s->model, *s->data, s->nextQ(), s->v, s->qdd).data());
  }));
  // Pinocchio fills the upper triangle of M only.
  bestOf(benchmark::RegisterBenchmark(("crba/" + tree + "/" + peer).c_str(), [s](benchmark::State& st) {
    for (auto _ : st) benchmark::DoNotOptimize(pin::crba(s->model, *s->data, s->nextQ()).data());
  }));
  bestOf(benchmark::RegisterBenchmark(("fk/" + tree + "/" + peer).c_str(), [s](benchmark::State& st) {
    for (auto _ : st) {
      pin::forwardKinematics(s->model, *s->data, s->nextQ(), s->v);
      benchmark::DoNotOptimize(s->data->v.back());
    }
  }));
}

}  // namespace

void registerPinocchio(const std::string& tree, const ModelDescription& description) {
  auto revolute = makeState(description, false);
  registerCases(tree, "pinocchio", revolute);
  bestOf(benchmark::RegisterBenchmark(("aba/" + tree + "/pin_world").c_str(), [revolute](benchmark::State& st) {
    State& s = *revolute;
    for (auto _ : st) {
      benchmark::DoNotOptimize(pin::aba(s.model, *s.data, s.nextQ(), s.v, s.tau, pin::Convention::WORLD).data());
    }
  }));
  // Only trees with multi-DOF rotational joints differ in the spherical mapping.
  bool multiDof = false;
  for (const JointDescription& j : description.joints) {
    multiDof = multiDof || j.type == JointType::Rot2 || j.type == JointType::Rot3;
  }
  if (multiDof) registerCases(tree, "pin_sph", makeState(description, true));
}

}  // namespace stuntman::bench
