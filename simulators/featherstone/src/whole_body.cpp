// Whole-body quantities as sums over bodies of RBDA §2.13 (momentum, kinetic energy) and §9.4
// (centre of mass). Each body's terms are formed in its own coordinates and moved to the world
// with ^iX_0 (data.X_0).
#include "stuntman/featherstone/whole_body.hpp"

#include "stuntman/featherstone/kinematics.hpp"

namespace stuntman::fs {

Vec3 centreOfMass(const Model& model, const Data& data) {
  Vec3 sum = Vec3::Zero();
  double mass = 0.0;
  for (int i = 0; i < model.nBodies; ++i) {
    sum += model.I[i].m * pointPosition(data, i, model.I[i].com());
    mass += model.I[i].m;
  }
  return mass > 0.0 ? Vec3(sum / mass) : Vec3::Zero();
}

Vec3 centreOfMassVelocity(const Model& model, const Data& data) {
  // The linear momentum divided by the mass.
  const double mass = model.totalMass;
  return mass > 0.0 ? Vec3(spatialMomentum(model, data).tail<3>() / mass) : Vec3::Zero();
}

double kineticEnergy(const Model& model, const Data& data, ConstVecRef v) {
  double T = 0.0;
  for (int i = 0; i < model.nBodies; ++i) T += 0.5 * data.v[i].dot(model.I[i].apply(data.v[i]));
  if (model.hasArmature) T += 0.5 * (model.armature.array() * v.array().square()).sum();
  return T;
}

double potentialEnergy(const Model& model, const Data& data) {
  double V = 0.0;
  for (int i = 0; i < model.nBodies; ++i) {
    V -= model.I[i].m * model.gravity.dot(pointPosition(data, i, model.I[i].com()));
  }
  return V;
}

Vec6 spatialMomentum(const Model& model, const Data& data) {
  Vec6 h = Vec6::Zero();
  for (int i = 0; i < model.nBodies; ++i) h += data.X_0[i].transposeApplyForce(model.I[i].apply(data.v[i]));
  return h;
}

}  // namespace stuntman::fs
