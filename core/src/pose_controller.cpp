// Pose controllers: parsing the state machine of a controller file and stepping it.
#include "stuntman/pose_controller.hpp"

#include "stuntman/params.hpp"

#include <algorithm>
#include <cstdio>

namespace stuntman {

namespace {

Location locate(const YAML::Node& n, const std::string& file, const std::string& key) {
  const YAML::Mark m = n.Mark();
  return Location{file, m.line >= 0 ? m.line + 1 : 0, m.column >= 0 ? m.column + 1 : 0, key};
}

void checkKeys(const YAML::Node& n, const std::vector<std::string>& keys, const std::string& file, const std::string& key) {
  for (const auto& kv : n) {
    const std::string k = kv.first.Scalar();
    if (std::find(keys.begin(), keys.end(), k) == keys.end()) {
      std::string all;
      for (const auto& s : keys) all += (all.empty() ? "" : ", ") + s;
      const std::string hint = didYouMean(k, keys);
      throw SceneError(locate(kv.first, file, key + "." + k),
                       "unknown key '" + k + "'" + (hint.empty() ? "; expected one of: " + all : hint));
    }
  }
}

double number(const YAML::Node& n, const std::string& file, const std::string& key) {
  try {
    return n.as<double>();
  } catch (const YAML::Exception&) {
    throw SceneError(locate(n, file, key), "expected a number, found '" + (n.IsScalar() ? n.Scalar() : "a " + std::string(n.IsMap() ? "mapping" : "list")) + "'");
  }
}

std::vector<int> channelsOf(const YAML::Node& nameNode, const ControlOutput& channels, const SensorConfig* roles,
                            const std::string& file, const std::string& key) {
  try {
    return channels.select(nameNode.Scalar(), roles);
  } catch (const Error& e) {
    throw SceneError(locate(nameNode, file, key), e.message());
  }
}

PoseSetting& settingFor(PoseState& s, int channel) {
  for (auto& p : s.settings)
    if (p.channel == channel) return p;
  s.settings.push_back(PoseSetting{channel});
  return s.settings.back();
}

std::string formatSeconds(double t) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", t);
  return buf;
}

}  // namespace

void PoseMachine::load(const YAML::Node& root, const std::string& file, const ConditionVocabulary& vocabulary,
                       const ControlOutput& channels, const SensorConfig* roles) {
  states_.clear();
  const YAML::Node states = root["states"];
  if (!states || !states.IsSequence() || states.size() == 0)
    throw SceneError(locate(states ? states : root, file, "states"), "a pose controller needs a list of 'states'");

  // Named poses.
  std::vector<std::pair<std::string, YAML::Node>> poses;
  if (const YAML::Node p = root["poses"]) {
    if (!p.IsMap()) throw SceneError(locate(p, file, "poses"), "expected a mapping of pose names to {DOF: angle}");
    for (const auto& kv : p) poses.emplace_back(kv.first.Scalar(), kv.second);
  }

  // First pass: the state names, so that `to` may name a later state.
  std::vector<std::string> names;
  for (size_t i = 0; i < states.size(); ++i) {
    const YAML::Node s = states[i];
    const std::string key = "states[" + std::to_string(i) + "]";
    if (!s.IsMap() || !s["name"]) throw SceneError(locate(s, file, key), "expected a state {name: N, pose: ..., transitions: [...]}");
    const std::string name = s["name"].Scalar();
    if (std::find(names.begin(), names.end(), name) != names.end())
      throw SceneError(locate(s["name"], file, key + ".name"), "state '" + name + "' is defined twice");
    names.push_back(name);
  }

  auto applyTargets = [&](PoseState& st, const YAML::Node& map, const std::string& key) {
    if (!map.IsMap()) throw SceneError(locate(map, file, key), "expected a mapping {DOF, joint or role: angle}");
    for (const auto& kv : map) {
      const double target = number(kv.second, file, key + "." + kv.first.Scalar());
      for (int c : channelsOf(kv.first, channels, roles, file, key + "." + kv.first.Scalar())) {
        PoseSetting& ps = settingFor(st, c);
        ps.hasTarget = true;
        ps.target = target;
      }
    }
  };

  for (size_t i = 0; i < states.size(); ++i) {
    const YAML::Node s = states[i];
    const std::string key = "states[" + std::to_string(i) + "]";
    checkKeys(s, {"name", "pose", "targets", "gain_scale", "gains", "limp", "transitions"}, file, key);
    PoseState st;
    st.name = names[i];
    // Targets: the named or inline pose, then `targets`.
    if (const YAML::Node pose = s["pose"]) {
      if (pose.IsScalar()) {
        auto it = std::find_if(poses.begin(), poses.end(), [&](const auto& p) { return p.first == pose.Scalar(); });
        if (it == poses.end()) {
          std::vector<std::string> known;
          for (const auto& p : poses) known.push_back(p.first);
          throw SceneError(locate(pose, file, key + ".pose"), "no pose named '" + pose.Scalar() + "'" + didYouMean(pose.Scalar(), known));
        }
        applyTargets(st, it->second, "poses." + it->first);
      } else {
        applyTargets(st, pose, key + ".pose");
      }
    }
    if (const YAML::Node t = s["targets"]) applyTargets(st, t, key + ".targets");
    // Gains: the state's scale on every DOF it sets, then per-DOF scales.
    const double scale = s["gain_scale"] ? number(s["gain_scale"], file, key + ".gain_scale") : 1.0;
    for (auto& ps : st.settings) ps.gainScale = scale;
    if (const YAML::Node g = s["gains"]) {
      if (!g.IsMap()) throw SceneError(locate(g, file, key + ".gains"), "expected a mapping {DOF, joint or role: gain scale}");
      for (const auto& kv : g) {
        const double gs = number(kv.second, file, key + ".gains." + kv.first.Scalar());
        for (int c : channelsOf(kv.first, channels, roles, file, key + ".gains." + kv.first.Scalar()))
          settingFor(st, c).gainScale = scale * gs;
      }
    }
    if (const YAML::Node l = s["limp"]) {
      if (!l.IsSequence()) throw SceneError(locate(l, file, key + ".limp"), "expected a list of DOF, joint or role names");
      for (size_t k = 0; k < l.size(); ++k)
        for (int c : channelsOf(l[k], channels, roles, file, key + ".limp[" + std::to_string(k) + "]")) settingFor(st, c).limp = true;
    }
    // Transitions.
    if (const YAML::Node ts = s["transitions"]) {
      if (!ts.IsSequence()) throw SceneError(locate(ts, file, key + ".transitions"), "expected a list of transitions");
      for (size_t k = 0; k < ts.size(); ++k) {
        const YAML::Node t = ts[k];
        const std::string tk = key + ".transitions[" + std::to_string(k) + "]";
        if (!t.IsMap()) throw SceneError(locate(t, file, tk), "expected {after: S, when: [...], to: STATE | status: ...}");
        checkKeys(t, {"after", "when", "to", "status"}, file, tk);
        PoseTransition tr;
        if (t["after"]) tr.after = number(t["after"], file, tk + ".after");
        tr.when = ConditionList::parse(t["when"], vocabulary, file, tk + ".when");
        if (tr.after < 0 && tr.when.empty())
          throw SceneError(locate(t, file, tk), "a transition needs 'after' (a time in the state) or 'when' (conditions)");
        if (const YAML::Node st2 = t["status"]) {
          const std::string v = st2.Scalar();
          if (v == "succeeded") tr.status = ControlStatus::Succeeded;
          else if (v == "failed") tr.status = ControlStatus::Failed;
          else throw SceneError(locate(st2, file, tk + ".status"), "expected 'succeeded' or 'failed', found '" + v + "'");
          if (t["to"]) throw SceneError(locate(t["to"], file, tk + ".to"), "a transition has either 'to' or 'status'");
        } else if (const YAML::Node to = t["to"]) {
          auto it = std::find(names.begin(), names.end(), to.Scalar());
          if (it == names.end())
            throw SceneError(locate(to, file, tk + ".to"), "no state named '" + to.Scalar() + "'" + didYouMean(to.Scalar(), names));
          tr.to = static_cast<int>(it - names.begin());
        } else {
          if (i + 1 >= states.size())
            throw SceneError(locate(t, file, tk), "the last state's transition needs 'to' or 'status'");
          tr.to = static_cast<int>(i) + 1;
        }
        // The reason shown in logs.
        if (tr.after >= 0) tr.reason = "after " + formatSeconds(tr.after) + " s";
        for (size_t c = 0; c < tr.when.size(); ++c)
          tr.reason += (tr.reason.empty() ? "when " : (c == 0 ? " and when " : ", ")) + tr.when.text(c);
        st.transitions.push_back(std::move(tr));
      }
    }
    states_.push_back(std::move(st));
  }
}

int PoseMachine::find(const std::string& name) const {
  for (size_t i = 0; i < states_.size(); ++i)
    if (states_[i].name == name) return static_cast<int>(i);
  return -1;
}

const std::string& PoseMachine::currentName() const {
  static const std::string none;
  return current_ >= 0 ? states_[static_cast<size_t>(current_)].name : none;
}

void PoseMachine::enter(int s, double time, ControlOutput& out) {
  current_ = s;
  enteredAt_ = time;
  for (const PoseSetting& p : states_[static_cast<size_t>(s)].settings) {
    const size_t c = static_cast<size_t>(p.channel);
    if (p.limp) {
      out.limp(c);
      continue;
    }
    if (p.hasTarget) out.setTarget(c, p.target);
    out.scaleGains(c, p.gainScale);
  }
}

void PoseMachine::start(double time, ControlOutput& out) {
  lastReason_.clear();
  if (!states_.empty()) enter(0, time, out);
}

ControlStatus PoseMachine::step(double time, const ConditionInputs& inputs, ControlOutput& out) {
  if (current_ < 0) return ControlStatus::Failed;
  const PoseState& st = states_[static_cast<size_t>(current_)];
  ConditionInputs in = inputs;
  in.phase = st.name;
  in.phaseTime = time - enteredAt_;
  for (const PoseTransition& t : st.transitions) {
    // Half a microsecond of slack so that `after: 0.5` fires at the control step at 0.5 s.
    if (t.after >= 0 && in.phaseTime < t.after - 5e-7) continue;
    if (!t.when.holds(in)) continue;
    lastReason_ = st.name + " -> " + (t.status != ControlStatus::Nominal ? controlStatusName(t.status)
                                                                          : states_[static_cast<size_t>(t.to)].name) +
                  ": " + t.reason;
    if (t.status != ControlStatus::Nominal) return t.status;
    enter(t.to, time, out);
    return ControlStatus::Nominal;
  }
  return ControlStatus::Nominal;
}

// ---------------------------------------------------------------------------------------------

PoseController::~PoseController() = default;

void PoseController::loadData(const YAML::Node& root, const std::string& file, const ConditionVocabulary& vocabulary) {
  data_ = root;
  file_ = file;
  vocabulary_ = vocabulary;
}

void PoseController::setup(const ControlContext& ctx, const ControlOutput& channels) {
  if (!data_) throw Error("pose controller '" + name() + "' has no interface file with 'states'");
  machine_.load(data_, file_, vocabulary_, channels, &ctx.sensorConfig);
  std::vector<std::string> names;
  for (size_t i = 0; i < machine_.stateCount(); ++i) names.push_back(machine_.state(i).name);
  declarePhases(names);
}

void PoseController::start(const ControlContext& ctx, ControlOutput& out) {
  machine_.start(ctx.time, out);
  setPhase(machine_.currentName(), ctx.time);
}

ControlStatus PoseController::step(const ControlContext& ctx, ControlOutput& out) {
  const ControlStatus status = machine_.step(ctx.time, conditionInputs(ctx), out);
  setPhase(machine_.currentName(), machine_.enteredAt());
  adjust(ctx, machine_.current(), out);
  return status;
}

}  // namespace stuntman
