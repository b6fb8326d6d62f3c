// The `pd_hold` actuator: holds each target system's joints at their rest pose (or the pose it
// starts in) with the model's default gains — a character standing as a stiff puppet, no balance.
#include "pd_servo.hpp"

#include "stuntman/plugin.hpp"

namespace {

using namespace stuntman;

const ParamDecl kParams[] = {
    {"hold", STUNTMAN_PARAM_STRING, "rest", "", 1, 0, "rest: the model's rest angles; start: the starting pose"},
    {"gain_scale", STUNTMAN_PARAM_DOUBLE, "1.0", "", 0.0, 100.0, "multiplies every default kp and kd"},
};

class PdHold : public Actuator {
 public:
  void configure(const Params& p) override {
    hold_ = p.getString("hold");
    if (hold_ != "rest" && hold_ != "start")
      throw SceneError(p.where("hold"), "expected 'rest' or 'start', found '" + hold_ + "'");
    scale_ = p.getDouble("gain_scale");
    for (size_t i = 0; i < servos_.size(); ++i) setGains(i);
  }

  void init(World&) override {
    servos_.clear();
    for (System* s : systems) {
      if (!s->model()) throw Error("pd_hold: system '" + s->name() + "' has no model");
      servos_.emplace_back(*s->model());
      setGains(servos_.size() - 1);
      if (hold_ == "start") servos_.back().holdCurrent(s->q);
    }
  }

  void exert(World&, Stage& stage) override {
    for (size_t i = 0; i < systems.size(); ++i)
      if (SystemStage* st = stage.find(systems[i])) servos_[i].apply(*st->q, *st->v, *st->tau);
  }

 private:
  void setGains(size_t i) {
    const ModelDescription& m = *systems[i]->model();
    PdServos fresh(m);
    for (size_t k = 0; k < fresh.channels().size(); ++k) {
      servos_[i].channels()[k].kp = scale_ * fresh.channels()[k].kp;
      servos_[i].channels()[k].kd = scale_ * fresh.channels()[k].kd;
    }
  }

  std::string hold_ = "rest";
  double scale_ = 1.0;
  std::vector<PdServos> servos_;
};

}  // namespace

STUNTMAN_PLUGIN("stuntman-pd-hold", "0.1.0",
                STUNTMAN_TYPE(Actuator, "pd_hold", PdHold, kParams,
                              "holds joints at their rest pose with the model's PD gains"))
