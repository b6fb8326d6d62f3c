// The `stand_to_sit` controller (§4.2.3 of The Virtual Stuntman, Faloutsos et al. 2001): from a
// quiet upright stance, sit down on a chair behind the character. A voluntary pose controller
// (goal `sit`) of three poses with time and sensor transitions (Fig. 5: "StandToSit 3 T & S" for
// the robot), all data in its interface file (assets/controllers/robot/stand_to_sit.yaml):
//   lower   hips and knees flex, the trunk leans forward and the arms reach forward, so that the
//           pelvis travels back and down towards the seat (S: the seat is touched, `touch.hip`);
//   sit     the paper's sitting posture q0 = [thigh −1.5, knee 1.5, waist 0] (T: settle time);
//   rest    the same posture with softer servos, held while the goal is `sit` (on_success:
//           continue — §5.1, the robot "will stay there").
// What the data cannot say: on activation every channel first returns to the model's rest targets
// and gains, so that nothing of the previous controller (the balance controller's torque-driven
// ankles) leaks into the first pose.
#include "stuntman/plugin.hpp"
#include "stuntman/pose_controller.hpp"

namespace {

using namespace stuntman;

class StandToSitController : public PoseController {
 public:
  void start(const ControlContext& ctx, ControlOutput& out) override {
    out.resetToDefaults();
    PoseController::start(ctx, out);
  }
};

}  // namespace

STUNTMAN_PLUGIN("stuntman-controller-stand-to-sit", "0.1.0",
                STUNTMAN_TYPE_NOPARAMS(Actuator, "stand_to_sit", StandToSitController,
                                       "sit down on a chair from an upright stance (Faloutsos et al. 2001, §4.2.3)"))
