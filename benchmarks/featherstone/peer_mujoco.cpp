// MuJoCo peer: the code-built trees as MJCF models (written here as a string), timed with
// mj_forward and mj_step.
//
// Mapping: each body's frame is our body frame, placed in its parent by the joint's parentPosition
// and parentRotation; its joints sit at the body origin in our order (MuJoCo composes the joints
// of a body one after the other, so Rot3's hinges about z, x, y are our intrinsic angles): Free →
// free joint, Planar → slide x, slide y, hinge z, Rot2/Rot3 → 2 or 3 hinges, Ball → ball. Mass,
// centre of mass and full inertia come from the description (<inertial>), not from geoms.
// Every joint has damping 2 N·m·s/rad, the PD-style damping of our rk4_step case.
//
// Cases:
//   aba/<tree>/mujoco            mj_forward, contact disabled (MuJoCo's forward dynamics: CRB,
//                                factorisation and solve, not an ABA)
//   rk4_step/<tree>/mujoco       mj_step, integrator RK4, contact disabled, h = 1 ms
//   contact_step/<tree>/mujoco   (free-rooted trees with feet) mj_step, integrator Euler (MuJoCo's
//                                default), the model standing on a floor plane with 8 sphere
//                                geoms (r = 1 cm) at our foot points, MuJoCo's default solver
//                                settings but friction 0.6; h = 0.5 ms as ours
//   contact_step/<tree>/mujoco_rk4   the same with the RK4 integrator
// contact_euler/<tree>/mujoco repeats the Euler contact case beside our semi-implicit Euler.
#include "peers.hpp"

#include "stuntman/featherstone/featherstone.hpp"

#include <benchmark/benchmark.h>
#include <mujoco/mujoco.h>

#include <cstdio>
#include <memory>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>

namespace stuntman::bench {

namespace {

std::string vec(const Vec3& v) {
  std::ostringstream s;
  s.precision(17);
  s << v.x() << ' ' << v.y() << ' ' << v.z();
  return s.str();
}

std::string mjcf(const ModelDescription& d, bool contact, const char* integrator, double h) {
  std::ostringstream x;
  x.precision(17);
  x << "<mujoco model=\"" << d.name << "\">\n"
    << "  <option timestep=\"" << h << "\" gravity=\"0 -9.81 0\" integrator=\"" << integrator << "\">\n"
    << (contact ? "" : "    <flag contact=\"disable\"/>\n") << "  </option>\n"
    << "  <default><joint damping=\"2\"/><geom friction=\"0.6 0.005 0.0001\"/></default>\n"
    << "  <worldbody>\n";
  // The floor: a plane whose normal (its local z) is the world's y.
  if (contact) x << "    <geom name=\"floor\" type=\"plane\" size=\"0 0 1\" quat=\"0.70710678118654752 -0.70710678118654752 0 0\"/>\n";
  const std::vector<FootPoint> feet = contact ? footPoints(d) : std::vector<FootPoint>{};
  // Bodies nest: write each body, then its children, recursively.
  auto writeBody = [&](auto& self, std::size_t i, int depth) -> void {
    const BodyDescription& b = d.bodies[i];
    const JointDescription& j = d.joints[i];
    const std::string pad(2 * depth + 4, ' ');
    const Quat r = j.parentRotation.normalized();
    Vec3 pos = j.parentPosition;
    if (i == 0 && contact) pos.y() += standingRootHeight(d) - 1e-3;  // standing, 1 mm deep
    x << pad << "<body name=\"" << b.name << "\" pos=\"" << vec(pos) << "\" quat=\"" << r.w() << ' ' << r.x() << ' '
      << r.y() << ' ' << r.z() << "\">\n";
    const Mat3& I = b.inertia;
    x << pad << "  <inertial pos=\"" << vec(b.com) << "\" mass=\"" << b.mass << "\" fullinertia=\"" << I(0, 0) << ' '
      << I(1, 1) << ' ' << I(2, 2) << ' ' << I(0, 1) << ' ' << I(0, 2) << ' ' << I(1, 2) << "\"/>\n";
    auto hinge = [&](const Vec3& axis, const char* type) {
      x << pad << "  <joint type=\"" << type << "\" axis=\"" << vec(axis.normalized()) << "\"/>\n";
    };
    switch (j.type) {
      case JointType::Fixed: break;
      case JointType::Free: x << pad << "  <joint type=\"free\"/>\n"; break;
      case JointType::Ball: x << pad << "  <joint type=\"ball\"/>\n"; break;
      case JointType::Revolute: hinge(j.axes[0], "hinge"); break;
      case JointType::Prismatic: hinge(j.axes[0], "slide"); break;
      case JointType::Planar:
        hinge(Vec3::UnitX(), "slide");
        hinge(Vec3::UnitY(), "slide");
        hinge(Vec3::UnitZ(), "hinge");
        break;
      case JointType::Rot2:
      case JointType::Rot3:
        for (int k = 0; k < (j.type == JointType::Rot2 ? 2 : 3); ++k) hinge(j.axes[k], "hinge");
        break;
    }
    for (const FootPoint& f : feet) {
      if (f.body == b.name) x << pad << "  <geom type=\"sphere\" size=\"0.01\" pos=\"" << vec(f.position) << "\"/>\n";
    }
    for (std::size_t c = i + 1; c < d.bodies.size(); ++c) {
      if (d.joints[c].parent == b.name) self(self, c, depth + 1);
    }
    x << pad << "</body>\n";
  };
  writeBody(writeBody, 0, 0);
  x << "  </worldbody>\n</mujoco>\n";
  return x.str();
}

struct Sim {
  mjModel* m = nullptr;
  mjData* d = nullptr;
  std::vector<mjtNum> q0, v0;  // the state each case starts from and returns to
  ~Sim() {
    if (d) mj_deleteData(d);
    if (m) mj_deleteModel(m);
  }
  void reset() {
    mju_copy(d->qpos, q0.data(), m->nq);
    mju_copy(d->qvel, v0.data(), m->nv);
    mju_zero(d->qfrc_applied, m->nv);
    d->time = 0.0;
  }
};

std::shared_ptr<Sim> load(const ModelDescription& desc, bool contact, const char* integrator, double h,
                          bool randomState) {
  const std::string xml = mjcf(desc, contact, integrator, h);
  char error[1000] = "";
  mjSpec* spec = mj_parseXMLString(xml.c_str(), nullptr, error, sizeof error);
  if (!spec) throw std::runtime_error(std::string("peer_mujoco: MJCF parse failed: ") + error + "\n" + xml);
  auto s = std::make_shared<Sim>();
  s->m = mj_compile(spec, nullptr);
  mj_deleteSpec(spec);
  if (!s->m) throw std::runtime_error("peer_mujoco: MJCF compile failed:\n" + xml);
  s->d = mj_makeData(s->m);
  s->q0.assign(s->m->qpos0, s->m->qpos0 + s->m->nq);
  s->v0.assign(s->m->nv, 0.0);
  if (randomState) {
    // A random valid configuration: qpos0 ⊕ a random tangent (quaternions stay unit).
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-0.5, 0.5);
    std::vector<mjtNum> dq(s->m->nv);
    for (int k = 0; k < s->m->nv; ++k) {
      dq[k] = u(rng);
      s->v0[k] = u(rng);
    }
    mj_integratePos(s->m, s->q0.data(), dq.data(), 1.0);
  }
  s->reset();
  return s;
}

// The mapping's check: at the zero configuration MuJoCo's joint-space inertia equals our CRBA's
// (the free root's block excepted, whose velocity coordinates differ: MuJoCo [v_world; ω_body],
// ours [ω; v] in body coordinates). Prints the largest difference.
void checkMassMatrix(const std::string& tree, const ModelDescription& description, const Sim& s) {
  const fs::Model model = fs::buildModel(description);
  fs::Data data(model);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(model.nq);
  if (description.joints[0].type == JointType::Free) q[6] = 1.0;  // identity (x, y, z, w)
  const Eigen::MatrixXd& H = fs::crba(model, data, q);
  mjData* d = mj_makeData(s.m);
  mj_forward(s.m, d);
  Eigen::Matrix<mjtNum, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> M(s.m->nv, s.m->nv);
  mj_fullM(s.m, d, M.data());
  mj_deleteData(d);
  const int skip = description.joints[0].type == JointType::Free ? 6 : 0;
  const int n = model.nv - skip;
  const double diff = (H.bottomRightCorner(n, n) - M.bottomRightCorner(n, n)).cwiseAbs().maxCoeff();
  std::fprintf(stderr, "mujoco %s: joint-space inertia %s ours at q = 0 (max |dH| = %.1e over %d DOF)\n", tree.c_str(),
               diff < 1e-9 ? "matches" : "DIFFERS FROM", diff, n);
}

}  // namespace

void registerMujoco(const std::string& tree, const ModelDescription& description) {
  // Forward dynamics and RK4 without contact, from a random state.
  auto free = load(description, false, "RK4", 1e-3, true);
  checkMassMatrix(tree, description, *free);
  bestOf(benchmark::RegisterBenchmark(("aba/" + tree + "/mujoco").c_str(), [free](benchmark::State& st) {
    Sim& s = *free;
    s.reset();
    std::mt19937 rng(9);
    std::uniform_real_distribution<double> u(-5.0, 5.0);
    for (int k = 0; k < s.m->nv; ++k) s.d->qfrc_applied[k] = u(rng);
    int flip = 0;
    for (auto _ : st) {
      s.d->qpos[0] += (flip ^= 1) ? 1e-3 : -1e-3;  // alternate two configurations
      mj_forward(s.m, s.d);
      benchmark::DoNotOptimize(s.d->qacc);
    }
  }));
  bestOf(benchmark::RegisterBenchmark(("rk4_step/" + tree + "/mujoco").c_str(), [free](benchmark::State& st) {
    Sim& s = *free;
    s.reset();
    int n = 0;
    for (auto _ : st) {
      if (++n == 1000) {  // stay near the benchmark state, as ours
        s.reset();
        n = 0;
      }
      mj_step(s.m, s.d);
      benchmark::DoNotOptimize(s.d->qpos);
    }
  }));
  // Standing on the floor with contacts, from rest (trees with a free root and feet).
  if (footPoints(description).empty() || description.joints[0].type != JointType::Free) return;
  auto contactCase = [](std::shared_ptr<Sim> sim) {
    return [sim](benchmark::State& st) {
      Sim& s = *sim;
      s.reset();
      int n = 0;
      long contacts = 0;
      for (auto _ : st) {
        if (++n == 200) {  // as ours: back to standing every 0.1 s
          s.reset();
          n = 0;
        }
        mj_step(s.m, s.d);
        contacts += s.d->ncon;
        benchmark::DoNotOptimize(s.d->qpos);
      }
      st.counters["contacts"] = static_cast<double>(contacts) / static_cast<double>(st.iterations());
    };
  };
  auto euler = load(description, true, "Euler", 5e-4, false);
  auto rk4 = load(description, true, "RK4", 5e-4, false);
  bestOf(benchmark::RegisterBenchmark(("contact_step/" + tree + "/mujoco").c_str(), contactCase(euler)));
  bestOf(benchmark::RegisterBenchmark(("contact_step/" + tree + "/mujoco_rk4").c_str(), contactCase(rk4)));
  bestOf(benchmark::RegisterBenchmark(("contact_euler/" + tree + "/mujoco").c_str(), contactCase(euler)));
}

}  // namespace stuntman::bench
