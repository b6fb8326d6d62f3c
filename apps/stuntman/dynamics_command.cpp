// `stuntman dynamics MODEL [--state FILE]`: the dynamics of a model at one state, for users
// debugging a model and for comparing engines on the same file.
//
// The state file (YAML or JSON, which is YAML) holds any of q, v, tau as lists; missing ones are
// the neutral configuration (the model's standing pose for q) and zeros. Prints the joint-space
// inertia H (CRBA), the bias forces C (RNEA at q̈ = 0, gravity included), q̈ from ABA and from
// H⁻¹(τ − C), their largest difference, the centre of mass and the energies.
#include "cli.hpp"

#include "stuntman/error.hpp"
#include "stuntman/featherstone/aba.hpp"
#include "stuntman/featherstone/build_model.hpp"
#include "stuntman/featherstone/configuration.hpp"
#include "stuntman/featherstone/crba.hpp"
#include "stuntman/featherstone/rnea.hpp"
#include "stuntman/featherstone/whole_body.hpp"
#include "stuntman/model_io.hpp"

#include <yaml-cpp/yaml.h>

#include <Eigen/Cholesky>

#include <cstdio>

namespace stuntman::cli {

namespace {

Eigen::VectorXd readVector(const YAML::Node& root, const char* key, Eigen::Index size, const std::string& file) {
  const YAML::Node n = root[key];
  if (!n) return Eigen::VectorXd();
  const Location where{file, n.Mark().line + 1, n.Mark().column + 1, key};
  if (!n.IsSequence()) throw Error(where, std::string("expected a list of numbers for '") + key + "'");
  if (static_cast<Eigen::Index>(n.size()) != size)
    throw Error(where, std::string("'") + key + "' must have " + std::to_string(size) + " numbers for this model, found " +
                           std::to_string(n.size()));
  Eigen::VectorXd x(size);
  for (Eigen::Index i = 0; i < size; ++i) x[i] = n[static_cast<size_t>(i)].as<double>();
  return x;
}

void printVector(const char* name, const Eigen::VectorXd& x) {
  std::printf("%s = [", name);
  for (Eigen::Index i = 0; i < x.size(); ++i) std::printf("%s%.9g", i ? ", " : "", x[i]);
  std::printf("]\n");
}

}  // namespace

int dynamicsCommand(const Args& args) {
  const Args pos = positionals(args, {"--state"});
  if (pos.size() != 1) throw Error("usage: stuntman dynamics MODEL [--state FILE]");
  const ModelDescription description = loadModelFile(pos[0]);
  const fs::Model model = fs::buildModel(description);
  fs::Data data(model);

  // Default state: standing (root at the standing height), at rest, no torques.
  Eigen::VectorXd q = fs::neutralConfiguration(model), v = Eigen::VectorXd::Zero(model.nv),
                  tau = Eigen::VectorXd::Zero(model.nv);
  if (!description.joints.empty() && description.joints[0].type == JointType::Free) q[1] = description.standingRootHeight;
  if (!description.joints.empty() && description.joints[0].type == JointType::Planar) q[1] = description.standingRootHeight;
  std::string stateFile;
  if (option(args, "--state", stateFile)) {
    YAML::Node root;
    try {
      root = YAML::LoadFile(stateFile);
    } catch (const YAML::Exception& e) {
      throw Error(Location{stateFile, e.mark.line + 1, e.mark.column + 1, ""}, "cannot read the state: " + e.msg);
    }
    if (Eigen::VectorXd x = readVector(root, "q", model.nq, stateFile); x.size()) q = x;
    if (Eigen::VectorXd x = readVector(root, "v", model.nv, stateFile); x.size()) v = x;
    if (Eigen::VectorXd x = readVector(root, "tau", model.nv, stateFile); x.size()) tau = x;
    fs::normalizeConfiguration(model, q);
  }

  const Eigen::MatrixXd H = fs::crba(model, data, q);
  Eigen::VectorXd C(model.nv), qddAba(model.nv);
  fs::biasForces(model, data, q, v, nullptr, C);
  fs::aba(model, data, q, v, tau, nullptr, qddAba);
  const Eigen::VectorXd qddCrba = H.ldlt().solve(tau - C);
  fs::forwardKinematics(model, data, q, v);
  const Vec3 com = fs::centreOfMass(model, data);
  const double kinetic = fs::kineticEnergy(model, data, v), potential = fs::potentialEnergy(model, data);

  std::printf("model %s: %d bodies, nq = %d, nv = %d, mass %.6g kg\n", description.name.c_str(), model.nBodies, model.nq,
              model.nv, model.totalMass);
  printVector("q", q);
  printVector("v", v);
  printVector("tau", tau);
  std::printf("mass matrix H (CRBA), %d x %d:\n", model.nv, model.nv);
  for (int i = 0; i < model.nv; ++i) {
    std::printf("  ");
    for (int j = 0; j < model.nv; ++j) std::printf("%11.5g", H(i, j));
    std::printf("\n");
  }
  printVector("bias forces C (RNEA, gravity included)", C);
  printVector("qdd (ABA)", qddAba);
  printVector("qdd (CRBA then solve)", qddCrba);
  std::printf("max |qdd_ABA - qdd_CRBA| = %.3g\n", (qddAba - qddCrba).cwiseAbs().maxCoeff());
  std::printf("centre of mass = [%.9g, %.9g, %.9g] m\n", com.x(), com.y(), com.z());
  std::printf("energy: kinetic %.9g J, potential %.9g J, total %.9g J\n", kinetic, potential, kinetic + potential);
  return 0;
}

}  // namespace stuntman::cli
