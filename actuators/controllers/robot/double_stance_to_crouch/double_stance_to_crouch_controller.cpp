// The `double_stance_to_crouch` controller (§4.2.11 of The Virtual Stuntman): from a double
// stance with the feet apart (after a protective step, or a split stance) to a symmetric crouch:
// "shift the COM over the front foot, then bring the back leg to a symmetric position". Three
// phases, sequenced in code because the leg targets come from inverse kinematics of the feet
// where they are; the targets and torques of each are the law of planar_biped/gather.hpp (shared
// with protective_step's closing step), with the parameters named as there:
//
//   shift   the pelvis blends over the front foot (`over`, `max_height`, `shift_time`), the trunk
//           leans (`lean_pitch`, `lean_waist`), in a wide stance the back heel rises
//           (`heel_raise`, `raise_below`), the ankles carry the COM `com_offset` ahead of the
//           front ankle. T: `shift_time`, then S: the COM within `com_tolerance` of its target
//           and slower than 0.15 m/s
//   gather  the back foot lifts and swings on an arc (`lift_height`) to beside the front foot,
//           in `swing_time`; the stance leg holds the pelvis, its ankle holds the COM over the
//           foot by the ankle strategy. S: the foot is down after 80 % of the swing; T:
//           `swing_time` + 1 s fails
//   settle  both legs take the same IK pose under the pelvis (symmetric crouch; the back leg and
//           the pelvis blend to it from the landing over `settle_time`), the ankles balance the
//           COM over the feet; O ends it.
#include "../planar_biped/gather.hpp"
#include "stuntman/biped/sagittal_biped.hpp"

#include "stuntman/param_table.hpp"
#include "stuntman/plugin.hpp"
#include "stuntman/trace.hpp"
#include "stuntman/world.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace {

using namespace stuntman;
using namespace stuntman::biped;

// The gather's settings under the method's own names (gather.hpp), and the trace.
struct Settings : GatherSettings {
  double trace;
};

constexpr auto kParams = makeParamTable<Settings>({
    {"over", &Settings::over, "-0.03", "m", -0.2, 0.3, "pelvis target ahead of the front ankle"},
    {"max_height", &Settings::maxHeight, "0.8", "m", 0.4, 0.88, "highest pelvis above the ankles"},
    {"shift_time", &Settings::shiftTime, "2.5", "s", 0.1, 10.0, "duration of the COM shift"},
    {"com_tolerance", &Settings::comTolerance, "0.04", "m", 0.0, 0.5, "COM error that allows the gather"},
    {"com_offset", &Settings::comOffset, "0.03", "m", -0.2, 0.3, "COM target ahead of the ankle(s)"},
    {"swing_time", &Settings::swingTime, "0.8", "s", 0.1, 5.0, "duration of the back foot's swing"},
    {"lift_height", &Settings::liftHeight, "0.08", "m", 0.0, 0.4, "apex of the swing above the ground"},
    {"com_stiffness", &Settings::comK, "1500", "N", 0.0, 1e5, "ankle strategy k_x, N*m per m"},
    {"com_damping", &Settings::comB, "400", "N*s", 0.0, 1e5, "ankle strategy b_x, N*m per m/s"},
    {"leg_stiffness", &Settings::legStiffness, "2.0", "", 0.0, 10.0, "× the model's gains on hips and knees"},
    {"lean_pitch", &Settings::leanPitch, "0", "rad", -0.2, 0.5, "pelvis pitched forward at the end of the shift"},
    {"lean_waist", &Settings::leanWaist, "0", "rad", -0.2, 0.8, "waist bend forward at the end of the shift"},
    {"heel_raise", &Settings::heelRaise, "0", "rad", 0.0, 1.0,
     "shift: the back heel may rise this much (wide stances)"},
    {"raise_below", &Settings::raiseBelow, "10", "m", 0.0, 10.0,
     "the heel rises only when, flat, the back leg would hold the pelvis lower than this above its ankle"},
    {"settle_over", &Settings::settleOver, "-0.03", "m", -0.2, 0.3, "settle: pelvis target ahead of the mean ankle"},
    {"settle_time", &Settings::settleTime, "0.01", "s", 0.005, 5.0,
     "settle: blend from the landing to the symmetric pose"},
    {"load_share", &Settings::loadShare, "true",
     "double stance: the ankle torque shared by the feet's loads (true) or equally (false)"},
    {"trace", &Settings::trace, "0", "s", 0.0, 10.0, "log the COM, feet and pelvis every this many s (0: off)"},
});

enum Phase { kShift, kGather, kSettle };
const char* const kPhaseNames[] = {"shift", "gather", "settle"};

class DoubleStanceToCrouch : public Controller {
 public:
  void configure(const Params& p) override {
    s_ = kParams.read(p);
    // Not parameters here: the settle keeps the pelvis height the shift left, and the back toe
    // stays where it is (Settings{} leaves rise and backToeOnFrontSole false).
    gather_.settings = s_;
    declarePhases({kPhaseNames, kPhaseNames + 3});
  }

  void setup(const ControlContext& ctx, const ControlOutput& channels) override { b_.resolve(ctx.model, channels); }

  void start(const ControlContext& ctx, ControlOutput& out) override {
    trace_.start(s_.trace);
    // The front foot is the one ahead along +x (the planar robot faces +x).
    const int front = b_.ankle(ctx, kLeft).x() >= b_.ankle(ctx, kRight).x() ? kLeft : kRight;
    gather_.start(ctx, out, b_, front);
    phase_ = kShift;
    setPhase("shift", ctx.time);
  }

  ControlStatus step(const ControlContext& ctx, ControlOutput& out) override {
    const double inPhase = ctx.time - phaseStart();
    const int fr = gather_.front(), bk = other(fr);
    const Sensors& s = ctx.sensors;
    switch (phase_) {
      case kShift:
        if (gather_.comOverFront(ctx, b_, inPhase)) {
          phase_ = kGather;
          setPhase("gather", ctx.time);
          gather_.startSwing(ctx, b_);
        }
        break;
      case kGather:
        if (gather_.swingLanded(ctx, b_, inPhase)) {
          phase_ = kSettle;
          setPhase("settle", ctx.time);
          gather_.startSettle(ctx, b_);
        } else if (gather_.swingTimedOut(inPhase)) {
          return ControlStatus::Failed;
        }
        break;
      case kSettle: break;
    }
    // The time in the phase now (a phase entered in this step starts at 0).
    const double t = ctx.time - phaseStart();
    const Gather::Stage stage =
        phase_ == kShift ? Gather::kShift : phase_ == kGather ? Gather::kSwing : Gather::kSettle;
    const Gather::Aim aim = gather_.apply(ctx, out, b_, stage, t);
    if (trace_.due(ctx.time)) {
      const Vec3 af = b_.ankle(ctx, fr), ab = b_.ankle(ctx, bk);
      const Vec3 pelvis = Biped::body(ctx, b_.pelvis).p;
      trace_(ctx.world, name(), ctx.time,
             "com %+.3f v %+.3f ref %+.3f front %+.3f%s back %+.3f%s hip %+.3f,%.3f target %+.3f,%.3f pitch %+.3f "
             "S %+.3f",
             s.com.x(), s.comVelocity.x(), aim.ref, af.x(), b_.footDown(ctx, fr) ? "*" : "", ab.x(),
             b_.footDown(ctx, bk) ? "*" : "", pelvis.x(), pelvis.y(), aim.hip.x(), aim.hip.y(), b_.pitch(ctx),
             s.comSupportDistance);
    }
    return ControlStatus::Nominal;
  }

 private:
  Biped b_;
  Gather gather_;
  Settings s_{};
  Trace trace_;
  Phase phase_ = kShift;
};

}  // namespace

STUNTMAN_PLUGIN("stuntman-controller-double-stance-to-crouch", "0.1.0",
                STUNTMAN_TYPE(Actuator, "double_stance_to_crouch", DoubleStanceToCrouch, kParams.decls,
                              "from a double stance with the feet apart to a symmetric crouch (§4.2.11)"))
