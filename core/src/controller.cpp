// The controller SDK's shared code: goals, the output channels, the interface file and the
// P / E / O checks (data first, then the controller's code hook).
#include "stuntman/controller.hpp"

#include "stuntman/params.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <limits>

namespace stuntman {

const char* controlStatusName(ControlStatus status) {
  switch (status) {
    case ControlStatus::Nominal: return "nominal";
    case ControlStatus::Succeeded: return "succeeded";
    case ControlStatus::Failed: return "failed";
  }
  return "?";
}

// ---------------------------------------------------------------------------------------------
// Goal

double Goal::number(size_t i, double fallback) const {
  return i < numbers.size() && !std::isnan(numbers[i]) ? numbers[i] : fallback;
}

std::string Goal::text() const {
  if (none()) return "none";
  std::string s = word;
  for (const auto& a : args) s += " " + a;
  return s;
}

Goal Goal::parse(const std::vector<std::string>& words) {
  Goal g;
  if (words.empty() || words[0] == "none") return g;
  g.word = words[0];
  for (size_t i = 1; i < words.size(); ++i) {
    g.args.push_back(words[i]);
    char* end = nullptr;
    const double x = std::strtod(words[i].c_str(), &end);
    g.numbers.push_back(end != words[i].c_str() && *end == '\0' ? x : std::numeric_limits<double>::quiet_NaN());
  }
  return g;
}

bool ControllerSpec::answers(const Goal& goal) const {
  if (goal.none()) return false;
  return std::any_of(goals.begin(), goals.end(), [&](const GoalSpec& g) { return g.word == goal.word; });
}

// ---------------------------------------------------------------------------------------------
// ControlOutput

ControlOutput::ControlOutput(const ModelDescription& model) {
  // The same channels as PdServos: scalar DOFs of non-root joints, in model order.
  int iq = 0, iv = 0;
  for (const auto& j : model.joints) {
    const bool scalar = j.type == JointType::Revolute || j.type == JointType::Prismatic || j.type == JointType::Rot2 ||
                        j.type == JointType::Rot3;
    if (scalar && !j.parent.empty()) {
      for (size_t k = 0; k < j.dofs.size(); ++k) {
        const DofDescription& d = j.dofs[k];
        defaults_.push_back(DofCommand{d.name, iq + static_cast<int>(k), iv + static_cast<int>(k), d.rest, d.kp, d.kd,
                                       0.0, true});
      }
    }
    iq += jointPositionCount(j.type);
    iv += jointDofCount(j.type);
  }
  dofs_ = defaults_;
}

int ControlOutput::find(std::string_view dofName) const {
  for (size_t i = 0; i < dofs_.size(); ++i)
    if (dofs_[i].name == dofName) return static_cast<int>(i);
  return -1;
}

std::vector<int> ControlOutput::select(std::string_view name, const SensorConfig* roles) const {
  std::vector<int> out;
  // A DOF name.
  if (const int i = find(name); i >= 0) return {i};
  // A joint name: every DOF named "joint.*".
  const std::string prefix = std::string(name) + ".";
  for (size_t i = 0; i < dofs_.size(); ++i)
    if (dofs_[i].name.compare(0, prefix.size(), prefix) == 0) out.push_back(static_cast<int>(i));
  if (!out.empty()) return out;
  // A posture role: its position coordinates.
  if (roles) {
    if (const std::vector<int>* coords = roles->role(name)) {
      for (int q : *coords)
        for (size_t i = 0; i < dofs_.size(); ++i)
          if (dofs_[i].q == q) out.push_back(static_cast<int>(i));
      if (!out.empty()) return out;
    }
  }
  std::vector<std::string> known;
  for (const auto& d : dofs_) {
    known.push_back(d.name);
    const std::string joint = d.name.substr(0, d.name.find('.'));
    if (std::find(known.begin(), known.end(), joint) == known.end()) known.push_back(joint);
  }
  if (roles)
    for (const auto& [role, coords] : roles->roles) known.push_back(role);
  throw Error("no actuated DOF, joint or role named '" + std::string(name) + "'" + didYouMean(std::string(name), known));
}

void ControlOutput::set(size_t i, double target, double kp, double kd) {
  DofCommand& d = dofs_[i];
  d.target = target;
  d.kp = kp;
  d.kd = kd;
  d.servo = true;
}

void ControlOutput::setGains(size_t i, double kp, double kd) {
  dofs_[i].kp = kp;
  dofs_[i].kd = kd;
  dofs_[i].servo = true;
}

void ControlOutput::scaleGains(size_t i, double scale) { setGains(i, scale * defaults_[i].kp, scale * defaults_[i].kd); }

void ControlOutput::limp(size_t i) {
  dofs_[i].servo = false;
  dofs_[i].kp = dofs_[i].kd = 0.0;
}

void ControlOutput::resetToDefaults(double gainScale) {
  for (size_t i = 0; i < dofs_.size(); ++i) {
    dofs_[i] = defaults_[i];
    dofs_[i].kp *= gainScale;
    dofs_[i].kd *= gainScale;
  }
}

void ControlOutput::clearTorques() {
  for (auto& d : dofs_) d.torque = 0.0;
}

// ---------------------------------------------------------------------------------------------
// Controller

Controller::~Controller() = default;

namespace {

Location locate(const YAML::Node& n, const std::string& file, const std::string& key) {
  const YAML::Mark m = n.Mark();
  return Location{file, m.line >= 0 ? m.line + 1 : 0, m.column >= 0 ? m.column + 1 : 0, key};
}

ArgType argTypeFromName(const std::string& s, const Location& where) {
  if (s == "number") return ArgType::Number;
  if (s == "integer") return ArgType::Integer;
  if (s == "word") return ArgType::Word;
  if (s == "rest") return ArgType::Rest;
  throw SceneError(where, "expected an argument type (number, integer, word, rest), found '" + s + "'");
}

GoalSpec parseGoal(const YAML::Node& n, const std::string& file, const std::string& key) {
  GoalSpec g;
  if (n.IsScalar()) {
    g.word = n.Scalar();
  } else if (n.IsMap()) {
    static const std::vector<std::string> kKeys{"word", "args", "help"};
    for (const auto& kv : n) {
      const std::string k = kv.first.Scalar();
      if (std::find(kKeys.begin(), kKeys.end(), k) == kKeys.end())
        throw SceneError(locate(kv.first, file, key + "." + k), "unknown key '" + k + "'" + didYouMean(k, kKeys));
    }
    if (!n["word"]) throw SceneError(locate(n, file, key), "a goal needs a 'word' (e.g. {word: walk})");
    g.word = n["word"].Scalar();
    g.help = n["help"] ? n["help"].Scalar() : "";
    if (const YAML::Node args = n["args"]) {
      if (!args.IsSequence()) throw SceneError(locate(args, file, key + ".args"), "expected a list of arguments");
      for (size_t i = 0; i < args.size(); ++i) {
        const YAML::Node a = args[i];
        const std::string ak = key + ".args[" + std::to_string(i) + "]";
        ArgSpec spec;
        if (a.IsScalar()) {
          spec.name = a.Scalar();
          spec.type = ArgType::Number;
        } else if (a.IsMap() && a["name"]) {
          spec.name = a["name"].Scalar();
          spec.type = a["type"] ? argTypeFromName(a["type"].Scalar(), locate(a["type"], file, ak + ".type"))
                                : ArgType::Number;
          spec.optional = a["optional"] && a["optional"].as<bool>();
        } else {
          throw SceneError(locate(a, file, ak), "expected an argument {name: N, type: number|integer|word, optional: B}");
        }
        g.args.push_back(spec);
      }
    }
  } else {
    throw SceneError(locate(n, file, key), "expected a goal word or {word: W, args: [...], help: H}");
  }
  const bool word = !g.word.empty() && std::all_of(g.word.begin(), g.word.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-';
  });
  if (!word || g.word == "none" || g.word == "goal" || g.word == "timeline")
    throw SceneError(locate(n, file, key), "a goal word is one word of letters, digits, '_' or '-', not 'none', 'goal' "
                                           "or 'timeline'; found '" + g.word + "'");
  if (g.help.empty()) g.help = "goal: " + g.word;
  return g;
}

}  // namespace

ConditionVocabulary Controller::vocabulary(const SensorConfig& sensors) const {
  ConditionVocabulary v;
  v.config = &sensors;
  v.values = valueNames_;
  v.phases = phases_;
  return v;
}

void Controller::loadSpec(const YAML::Node& root, const std::string& file, const SensorConfig& sensors) {
  ControllerSpec spec;
  spec.file = file;
  spec.priority = spec_.priority;
  spec.autonomous = spec_.autonomous;
  spec.continueOnSuccess = spec_.continueOnSuccess;
  spec.goals = spec_.goals;
  if (!root || root.IsNull()) {
    spec_ = std::move(spec);
    return;
  }
  if (!root.IsMap()) throw SceneError(locate(root, file, ""), "expected a controller interface (a mapping with priority, "
                                                              "preconditions, ...)");
  std::vector<std::string> keys{"priority", "autonomous", "goals", "on_success", "preconditions", "expected",
                                "postconditions", "params", "description"};
  const std::vector<std::string> extra = dataKeys();
  keys.insert(keys.end(), extra.begin(), extra.end());
  for (const auto& kv : root) {
    const std::string k = kv.first.Scalar();
    if (std::find(keys.begin(), keys.end(), k) == keys.end()) {
      const std::string hint = didYouMean(k, keys);
      std::string all;
      for (const auto& key : keys) all += (all.empty() ? "" : ", ") + key;
      throw SceneError(locate(kv.first, file, k), "unknown key '" + k + "'" + (hint.empty() ? "; expected one of: " + all : hint));
    }
  }
  try {
    if (const YAML::Node n = root["priority"]) {
      spec.priority = n.as<double>();
      if (!(spec.priority >= 0.0 && spec.priority < 10.0))
        throw SceneError(locate(n, file, "priority"), "expected a priority in [0, 10) (a matching goal adds 10, §5.1), "
                                                      "found " + n.Scalar());
    }
    if (const YAML::Node n = root["autonomous"]) spec.autonomous = n.as<bool>();
    if (const YAML::Node n = root["on_success"]) {
      const std::string s = n.Scalar();
      if (s != "end" && s != "continue")
        throw SceneError(locate(n, file, "on_success"), "expected 'end' or 'continue', found '" + s + "'");
      spec.continueOnSuccess = s == "continue";
    }
    if (const YAML::Node n = root["goals"]) {
      spec.goals.clear();
      if (n.IsSequence())
        for (size_t i = 0; i < n.size(); ++i) spec.goals.push_back(parseGoal(n[i], file, "goals[" + std::to_string(i) + "]"));
      else
        spec.goals.push_back(parseGoal(n, file, "goals"));
    }
    if (const YAML::Node n = root["description"]) spec.description = n.Scalar();
    if (const YAML::Node n = root["params"]) {
      if (!n.IsMap()) throw SceneError(locate(n, file, "params"), "expected a mapping of the controller's parameters");
      spec.params = n;
    }
  } catch (const YAML::Exception& e) {
    throw SceneError(Location{file, e.mark.line + 1, e.mark.column + 1, ""}, e.msg);
  }
  if (!spec.autonomous && spec.goals.empty())
    throw SceneError(locate(root, file, "autonomous"), "a voluntary controller (autonomous: false) needs 'goals' to be "
                                                       "chosen by");
  const ConditionVocabulary vocab = vocabulary(sensors);
  spec.preconditions = ConditionList::parse(root["preconditions"], vocab, file, "preconditions");
  const YAML::Node e = root["expected"];
  if (e && e.IsScalar() && e.Scalar() == "preconditions")
    spec.expected = spec.preconditions;
  else
    spec.expected = ConditionList::parse(e, vocab, file, "expected");
  spec.postconditions = ConditionList::parse(root["postconditions"], vocab, file, "postconditions");
  spec_ = std::move(spec);
  loadData(root, file, vocab);
}

int Controller::declareValue(const std::string& name) {
  for (size_t i = 0; i < valueNames_.size(); ++i)
    if (valueNames_[i] == name) return static_cast<int>(i);
  valueNames_.push_back(name);
  values_.push_back(0.0);
  return static_cast<int>(valueNames_.size()) - 1;
}

void Controller::setPhase(std::string_view name, double time) {
  if (phase_ == name) return;
  phase_.assign(name.data(), name.size());
  phaseStart_ = time;
}

void Controller::beginActivity(double time) {
  phase_.clear();
  phaseStart_ = time;
}

ConditionInputs Controller::conditionInputs(const ControlContext& ctx) const {
  ConditionInputs in;
  in.sensors = &ctx.sensors;
  in.time = ctx.controllerTime;
  in.phaseTime = ctx.time - phaseStart_;
  in.phase = phase_;
  in.args = ctx.goal.numbers;
  in.custom = values_;
  return in;
}

namespace {
bool check(const ConditionList& list, const ConditionInputs& in, const char* prefix, std::string* why) {
  const int failed = list.firstFailing(in);
  if (failed < 0) return true;
  if (why) *why = std::string(prefix) + list.explain(static_cast<size_t>(failed), in);
  return false;
}
}  // namespace

bool Controller::checkPreconditions(const ControlContext& ctx, std::string* why) {
  if (!check(spec_.preconditions, conditionInputs(ctx), "P: ", why)) return false;
  std::string reason;
  if (preconditions(ctx, reason)) return true;
  if (why) *why = "P: " + (reason.empty() ? std::string("preconditions() is false") : reason);
  return false;
}

bool Controller::checkExpected(const ControlContext& ctx, std::string* why) {
  if (!check(spec_.expected, conditionInputs(ctx), "E: ", why)) return false;
  std::string reason;
  if (expectedPerformance(ctx, reason)) return true;
  if (why) *why = "E: " + (reason.empty() ? std::string("expectedPerformance() is false") : reason);
  return false;
}

bool Controller::checkPostconditions(const ControlContext& ctx, std::string* why) {
  if (spec_.postconditions.empty()) {
    if (why) *why = "O: no post-conditions";
    return false;
  }
  if (!check(spec_.postconditions, conditionInputs(ctx), "O: ", why)) return false;
  std::string reason;
  if (postconditions(ctx, reason)) {
    if (why) {
      std::string all;
      for (size_t i = 0; i < spec_.postconditions.size(); ++i)
        all += (i ? ", " : "") + spec_.postconditions.text(i);
      *why = "O: " + all;
    }
    return true;
  }
  if (why) *why = "O: " + (reason.empty() ? std::string("postconditions() is false") : reason);
  return false;
}

}  // namespace stuntman
