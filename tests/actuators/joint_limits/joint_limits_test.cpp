// The joint_limits actuator on the skeleton (free root: q and v indices differ by one) and on the
// robot (planar root), driven through a hand-made integrator stage.
#include "exponential_spring.hpp"

#include "stuntman/model_io.hpp"
#include "stuntman/scene.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace stuntman;

namespace {

class ModelOnly : public System {
 public:
  explicit ModelOnly(ModelDescription m) : model_(std::move(m)) {}
  const ModelDescription* model() const override { return &model_; }
  void init(World&) override {
    q = Eigen::VectorXd::Zero(model_.positionCount());
    v = Eigen::VectorXd::Zero(model_.dofCount());
    bodies.assign(model_.bodies.size(), BodyState{});
  }

 private:
  ModelDescription model_;
};

struct Rig {
  Registry registry;
  std::unique_ptr<World> world;
  System* system = nullptr;
};

std::unique_ptr<Rig> rig(const std::string& modelFile) {
  auto r = std::make_unique<Rig>();
  r->registry.loadFolders({STUNTMAN_PLUGIN_BUILD_DIR});
  r->world = std::make_unique<World>();
  r->system = &r->world->add(Instance<System>(new ModelOnly(loadModelFile(modelFile)), InstanceDeleter{}));
  const TypeEntry* t = r->registry.find(Kind::Actuator, "joint_limits");
  REQUIRE(t);
  Object& a = r->world->create(r->registry, Kind::Actuator, "joint_limits", "limits",
                               Params::check(YAML::Load("{}"), t->params, "test", "limits"));
  static_cast<Actuator&>(a).systems = {r->system};
  r->world->init();
  return r;
}

// Position and velocity index of a named one-angle DOF.
std::pair<int, int> indices(const ModelDescription& m, const std::string& dof) {
  int iq = 0;
  for (size_t j = 0; j < m.joints.size(); ++j) {
    for (size_t k = 0; k < m.joints[j].dofs.size(); ++k)
      if (m.joints[j].dofs[k].name == dof) return {iq + static_cast<int>(k), m.dofOffset(static_cast<int>(j)) + static_cast<int>(k)};
    iq += jointPositionCount(m.joints[j].type);
  }
  FAIL("no DOF " << dof);
  return {-1, -1};
}

Eigen::VectorXd exertAt(Rig& r, const Eigen::VectorXd& q, const Eigen::VectorXd& v) {
  Eigen::VectorXd tau = Eigen::VectorXd::Zero(v.size());
  std::vector<Wrench> wrenches(r.system->bodies.size());
  SystemStage st{r.system, &q, &v, r.system->bodies, &tau, wrenches};
  Stage stage{0.0, true, std::span<SystemStage>(&st, 1)};
  r.world->exert(stage);
  return tau;
}

}  // namespace

TEST_CASE("joint_limits pushes a violated skeleton knee back, on the right coordinate", "[joint_limits]") {
  auto r = rig(STUNTMAN_SOURCE_DIR "/assets/models/skeleton.yaml");
  const ModelDescription& m = *r->system->model();
  const auto [iq, iv] = indices(m, "knee_l.flex");
  CHECK(iq == iv + 1);  // the free root has 7 position and 6 velocity coordinates
  Eigen::VectorXd q = Eigen::VectorXd::Zero(m.positionCount()), v = Eigen::VectorXd::Zero(m.dofCount());
  q[6] = 1.0;  // identity root quaternion (x, y, z, w)
  // Knee range [-0.05, 2.27] rad: hyper-extended by 0.25 rad, still extending at -1 rad/s.
  q[iq] = -0.30;
  v[iv] = -1.0;
  const Eigen::VectorXd tau = exertAt(*r, q, v);
  CHECK(tau[iv] == Approx(10 * (std::exp(0.25) - 1) + 10));
  // Nothing else moves: every other DOF is within its range.
  Eigen::VectorXd others = tau;
  others[iv] = 0;
  CHECK(others.norm() == 0.0);
  // Over-flexed by 0.2 rad at rest: pushed back down.
  q[iq] = 2.47;
  v[iv] = 0;
  CHECK(exertAt(*r, q, v)[iv] == Approx(-10 * (std::exp(0.2) - 1)));
}

TEST_CASE("joint_limits leaves the free root's quaternion alone and acts on rot3 DOFs", "[joint_limits]") {
  auto r = rig(STUNTMAN_SOURCE_DIR "/assets/models/skeleton.yaml");
  const ModelDescription& m = *r->system->model();
  Eigen::VectorXd q = Eigen::VectorXd::Zero(m.positionCount()), v = Eigen::VectorXd::Zero(m.dofCount());
  // A root far from identity and fast: no root torques (Free joints are skipped).
  q.segment<4>(3) = Eigen::Vector4d(0.5, 0.5, 0.5, 0.5);
  v.head<6>().setConstant(50.0);
  CHECK(exertAt(*r, q, v).norm() == 0.0);
  // The second DOF of hip_l (rot3): beyond its upper limit.
  const DofDescription& abd = m.joints[static_cast<size_t>(m.jointIndex("hip_l"))].dofs[1];
  const auto [iq, iv] = indices(m, abd.name);
  q[iq] = abd.upper + 0.1;
  CHECK(exertAt(*r, q, v)[iv] == Approx(-10 * (std::exp(0.1) - 1)));
}

TEST_CASE("joint_limits on the planar robot: the root rotation is unlimited, the hinges are", "[joint_limits]") {
  auto r = rig(STUNTMAN_SOURCE_DIR "/assets/models/robot.yaml");
  const ModelDescription& m = *r->system->model();
  Eigen::VectorXd q = Eigen::VectorXd::Zero(m.positionCount()), v = Eigen::VectorXd::Zero(m.dofCount());
  q[2] = 5.0;  // root pitch, unlimited
  CHECK(exertAt(*r, q, v).norm() == 0.0);
  const auto [iq, iv] = indices(m, "waist.flex");  // [-0.52, 1.22]
  q[iq] = -0.62;
  CHECK(exertAt(*r, q, v)[iv] == Approx(10 * (std::exp(0.1) - 1)));
}
