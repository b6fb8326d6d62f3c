// Time integrators of the equations of motion q̈ = ABA(q, v, τ, f_ext): classic explicit RK4 and
// semi-implicit (symplectic) Euler, with a divergence guard.
//
// Both take the loads as a callback evaluated at every stage, because actuators (PD servos,
// penalty contact) depend on the stage's state:
//   void loads(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& v, const Data& data,
//              Eigen::VectorXd& tau, BodyForces& fext);
// `data` holds forwardKinematics(q, v) of that stage (world poses, body velocities); tau (nv) and
// fext (one world-frame spatial force per body, external_forces.hpp) arrive zeroed.
// The callback is a template parameter: a lambda is inlined and nothing allocates in a step.
//
// RK4 on the configuration manifold (Munthe-Kaas, BIT 38, 1998, "RKMK"): stage positions are
// q_0 ⊕ ξ with ξ the tangent coordinates, advanced by ξ̇ = dexp⁻¹_{-ξ}(v) (configuration.hpp), so
// the method keeps its fourth order on quaternions too; velocities are vectors and use plain RK4.
//   k1 = f(t, q0, v0)                                 ξ̇1 = v0
//   ξ2 = h/2 ξ̇1,  v2 = v0 + h/2 a1,  a2 = f(t+h/2, q0⊕ξ2, v2),  ξ̇2 = dexp⁻¹(ξ2, v2)
//   ξ3 = h/2 ξ̇2,  v3 = v0 + h/2 a2,  a3 = f(t+h/2, q0⊕ξ3, v3),  ξ̇3 = dexp⁻¹(ξ3, v3)
//   ξ4 = h ξ̇3,    v4 = v0 + h a3,    a4 = f(t+h,   q0⊕ξ4, v4),  ξ̇4 = dexp⁻¹(ξ4, v4)
//   q1 = q0 ⊕ h/6 (ξ̇1 + 2ξ̇2 + 2ξ̇3 + ξ̇4),  v1 = v0 + h/6 (a1 + 2a2 + 2a3 + a4)
// Semi-implicit Euler: v1 = v0 + h f(t, q0, v0), q1 = q0 ⊕ h v1 (symplectic for conservative
// systems: bounded energy error).
//
// Divergence guard: if the new q or v has a NaN/Inf, or a velocity coordinate exceeds
// settings.maxSpeed, step() returns Diverged naming the body whose coordinates went bad and the
// time, and leaves q and v at their last finite values (the state before the step).
#pragma once

#include "stuntman/featherstone/aba.hpp"
#include "stuntman/featherstone/configuration.hpp"

#include <string_view>

namespace stuntman::fs {

struct IntegratorSettings {
  double maxSpeed = 1e4;  // rad/s or m/s per velocity coordinate; beyond it the state is exploding
};

struct StepStatus {
  enum class Code { Ok, Diverged };
  Code code = Code::Ok;
  int body = -1;               // body whose coordinates went bad (-1 when Ok)
  std::string_view bodyName;   // its name, a view into the Model
  double time = 0.0;           // simulated time at the start of the failed step, s
  const char* reason = "";     // "not finite" or "speed above bound"

  bool ok() const { return code == Code::Ok; }
};

namespace detail {
// Checks (q, v); on failure fills status. Defined in integrators.cpp.
StepStatus checkState(const Model& model, const IntegratorSettings& settings, double time,
                      const Eigen::VectorXd& q, const Eigen::VectorXd& v);
}  // namespace detail

// Shared by both integrators: the model, a Data, and the per-stage load buffers.
class IntegratorBase {
 public:
  explicit IntegratorBase(const Model& model, IntegratorSettings settings = {});
  const Model& model() const { return *model_; }
  // The Data of the last stage evaluated (not the final state of the step).
  const Data& data() const { return data_; }
  IntegratorSettings settings;

 protected:
  // q̈ at (t, q, v): kinematics, loads, then ABA without repeating its first pass.
  template <class Loads>
  void accelerations(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& v, Eigen::VectorXd& qdd,
                     Loads& loads) {
    forwardKinematics(*model_, data_, q, v);
    tau_.setZero();
    clearForces(fext_);
    loads(t, q, v, static_cast<const Data&>(data_), tau_, fext_);
    abaAfterKinematics(*model_, data_, tau_, &fext_, qdd);
  }

  const Model* model_;
  Data data_;
  Eigen::VectorXd tau_;
  BodyForces fext_;
  Eigen::VectorXd qNew_, vNew_;
};

class Rk4Integrator : public IntegratorBase {
 public:
  explicit Rk4Integrator(const Model& model, IntegratorSettings settings = {});

  // Advances (q, v) from time t by h. On Diverged, q and v are left unchanged.
  template <class Loads>
  StepStatus step(double t, double h, Eigen::VectorXd& q, Eigen::VectorXd& v, Loads&& loads) {
    const Model& m = *model_;
    accelerations(t, q, v, a_[0], loads);
    xiDot_[0] = v;
    for (int s = 1; s < 4; ++s) {
      const double c = s < 3 ? 0.5 * h : h;
      xi_ = c * xiDot_[s - 1];
      vStage_ = v + c * a_[s - 1];
      integrate(m, q, xi_, 1.0, qStage_);
      accelerations(t + c, qStage_, vStage_, a_[s], loads);
      tangentRate(m, xi_, vStage_, xiDot_[s]);
    }
    xi_ = (h / 6.0) * (xiDot_[0] + 2.0 * xiDot_[1] + 2.0 * xiDot_[2] + xiDot_[3]);
    vNew_ = v + (h / 6.0) * (a_[0] + 2.0 * a_[1] + 2.0 * a_[2] + a_[3]);
    integrate(m, q, xi_, 1.0, qNew_);
    const StepStatus status = detail::checkState(m, settings, t, qNew_, vNew_);
    if (status.ok()) {
      q = qNew_;  // copies (no swap): callers may hold views of q's and v's storage
      v = vNew_;
    }
    return status;
  }

 private:
  Eigen::VectorXd a_[4], xiDot_[4];
  Eigen::VectorXd xi_, qStage_, vStage_;
};

class SemiImplicitEulerIntegrator : public IntegratorBase {
 public:
  explicit SemiImplicitEulerIntegrator(const Model& model, IntegratorSettings settings = {});

  // Advances (q, v) from time t by h. On Diverged, q and v are left unchanged.
  template <class Loads>
  StepStatus step(double t, double h, Eigen::VectorXd& q, Eigen::VectorXd& v, Loads&& loads) {
    accelerations(t, q, v, a_, loads);
    vNew_ = v + h * a_;
    integrate(*model_, q, vNew_, h, qNew_);
    const StepStatus status = detail::checkState(*model_, settings, t, qNew_, vNew_);
    if (status.ok()) {
      q = qNew_;  // copies (no swap): callers may hold views of q's and v's storage
      v = vNew_;
    }
    return status;
  }

 private:
  Eigen::VectorXd a_;
};

// A loads callback that applies nothing (free motion under gravity).
struct NoLoads {
  void operator()(double, const Eigen::VectorXd&, const Eigen::VectorXd&, const Data&, Eigen::VectorXd&,
                  BodyForces&) const {}
};

}  // namespace stuntman::fs
