// Non-template parts of the integrators: buffer sizing and the divergence guard.
#include "stuntman/featherstone/integrators.hpp"

#include <algorithm>
#include <cmath>

namespace stuntman::fs {

namespace detail {

StepStatus checkState(const Model& model, const IntegratorSettings& settings, double time, const Eigen::VectorXd& q,
                      const Eigen::VectorXd& v) {
  StepStatus status;
  int badQ = -1, badV = -1;
  for (int k = 0; k < model.nq && badQ < 0; ++k) {
    if (!std::isfinite(q[k])) badQ = k;
  }
  for (int k = 0; k < model.nv && badV < 0; ++k) {
    if (!(std::abs(v[k]) <= settings.maxSpeed)) badV = k;  // also catches NaN
  }
  if (badQ < 0 && badV < 0) return status;
  // Report the first body (in tree order) with a bad coordinate.
  const int bodyQ = badQ < 0 ? model.nBodies : model.bodyOfPosition(badQ);
  const int bodyV = badV < 0 ? model.nBodies : model.bodyOfVelocity(badV);
  status.code = StepStatus::Code::Diverged;
  status.body = std::min(bodyQ, bodyV);
  status.bodyName = model.bodyNames[status.body];
  status.time = time;
  const bool speed = bodyV < bodyQ && std::isfinite(v[badV]);
  status.reason = speed ? "speed above bound" : "not finite";
  return status;
}

}  // namespace detail

IntegratorBase::IntegratorBase(const Model& model, IntegratorSettings s)
    : settings(s),
      model_(&model),
      data_(model),
      tau_(Eigen::VectorXd::Zero(model.nv)),
      fext_(model.nBodies, Vec6::Zero()),
      qNew_(Eigen::VectorXd::Zero(model.nq)),
      vNew_(Eigen::VectorXd::Zero(model.nv)) {}

Rk4Integrator::Rk4Integrator(const Model& model, IntegratorSettings s)
    : IntegratorBase(model, s),
      xi_(Eigen::VectorXd::Zero(model.nv)),
      qStage_(Eigen::VectorXd::Zero(model.nq)),
      vStage_(Eigen::VectorXd::Zero(model.nv)) {
  for (int k = 0; k < 4; ++k) {
    a_[k] = Eigen::VectorXd::Zero(model.nv);
    xiDot_[k] = Eigen::VectorXd::Zero(model.nv);
  }
}

SemiImplicitEulerIntegrator::SemiImplicitEulerIntegrator(const Model& model, IntegratorSettings s)
    : IntegratorBase(model, s), a_(Eigen::VectorXd::Zero(model.nv)) {}

}  // namespace stuntman::fs
