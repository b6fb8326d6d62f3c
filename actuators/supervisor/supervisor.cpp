// The `supervisor` actuator: the composition framework of The Virtual Stuntman (Faloutsos,
// van de Panne, Terzopoulos 2001, §2), one per character.
//
// Every control step, on the committed state:
//   1. compute the shared sensors once (§3; sensors.hpp);
//   2. if a specialist controller is active, check its expected performance E (failure) and its
//      post-conditions O (success; `on_success: continue` holds the goal state instead);
//   3. start a bid when the user's goal changed, when no controller but the default is active, or
//      when the active one failed or succeeded: every controller that may bid evaluates P
//      (voluntary ones only when the goal names them; ones that failed within
//      `immediate_failure` s of winning sit out `ban_time` s — the paper's footnote 2); a
//      matching goal adds `goal_boost` (10, §5.1) to the bid; the highest bid wins, the default
//      controller (§4.1) holds when nobody bids;
//   4. step the active controller: its status, PD targets, gains and direct torques.
// At every integrator stage the supervisor turns the active output into torques with PD servos
// from the stage state (q, q̇), and adds the exponential-spring joint limits of §3. Controllers
// never write the state and never apply root forces.
//
// Observability: every bid that differs from the last (who bid with what priority, which
// condition kept each other one out), every transition (time, from, to, reason), every phase
// change and goal go to the world log ("bid", "transition", "phase", "goal"; "status" when a
// controller with `on_success: continue` first reaches its post-conditions) and into a timeline
// that `timeline FILE` (a console verb) or the `timeline_file` parameter writes as JSON.
//
// Controllers are Actuator plugins deriving from stuntman::Controller (controller.hpp); the
// supervisor loads them by type name with its own Registry from the scene's plugin folders,
// `plugin_path` and defaultPluginFolders().
#include "pd_servo.hpp"
#include "exponential_spring.hpp"

#include "stuntman/controller.hpp"
#include "stuntman/perlin.hpp"
#include "stuntman/plugin.hpp"
#include "stuntman/scene.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>

namespace stuntman {

namespace {

namespace fs = std::filesystem;

const ParamDecl kParams[] = {
    {"controllers", STUNTMAN_PARAM_NODE, "[]", "", 1, 0,
     "the controllers: a list of {type: T, conditions: FILE, name: N, params: {...}} or type names"},
    {"default", STUNTMAN_PARAM_STRING, "default", "", 1, 0,
     "the default controller (§4.1): the name of a listed controller, or a type name"},
    {"immediate_failure", STUNTMAN_PARAM_DOUBLE, "0.05", "s", 0.0, 10.0,
     "a controller that fails within this time of winning a bid is banned from bidding"},
    {"ban_time", STUNTMAN_PARAM_DOUBLE, "1.0", "s", 0.0, 1e6, "how long a controller that failed at once may not bid"},
    {"goal_boost", STUNTMAN_PARAM_DOUBLE, "10", "", 0.0, 1e6,
     "added to the bid of a controller the user's goal names (§5.1: such a bid is above 10)"},
    {"joint_limits", STUNTMAN_PARAM_BOOL, "true", "", 1, 0, "apply the exponential-spring joint limits of §3"},
    {"limit_stiffness", STUNTMAN_PARAM_DOUBLE, "10", "N*m", 0.0, 1e6, "k_s^l of the joint-limit springs (§3: 10)"},
    {"limit_exponent", STUNTMAN_PARAM_DOUBLE, "1", "1/rad", 0.0, 1e3, "k_s^e of the joint-limit springs (§3: 1)"},
    {"limit_damping", STUNTMAN_PARAM_DOUBLE, "10", "N*m*s/rad", 0.0, 1e6, "k_d of the joint-limit springs (§3: 10)"},
    {"plugin_path", STUNTMAN_PARAM_STRING_LIST, "[]", "", 1, 0,
     "more folders with controller libraries, relative to the scene, searched first"},
    {"not_ground", STUNTMAN_PARAM_STRING_LIST, "[]", "", 1, 0,
     "objects whose contacts do not count as ground for the sensors (a chair)"},
    {"timeline_file", STUNTMAN_PARAM_STRING, "", "", 1, 0,
     "write the bids, transitions and phases as JSON to this file at shutdown (relative to the working folder)"},
    {"log_bids", STUNTMAN_PARAM_BOOL, "true", "", 1, 0, "write bids to the world log (transitions are always written)"},
};

std::string format(const char* fmt, double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, x);
  return buf;
}

std::string jsonString(const std::string& s) {
  std::string out = "\"";
  for (const char c : s) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) out += format("\\u%04x", static_cast<double>(static_cast<int>(c)));
        else out += c;
    }
  }
  return out + "\"";
}

// "E: com.speed < 0.3 (com.speed = 0.41)" without its values, for telling bids apart.
std::string withoutValues(const std::string& why) {
  const size_t open = why.rfind(" (");
  return open != std::string::npos && !why.empty() && why.back() == ')' ? why.substr(0, open) : why;
}

struct Bid {
  std::string controller;
  double priority = 0.0;
};
struct Exclusion {
  std::string controller, why;
};
struct BidRecord {
  double time = 0.0;
  std::string goal, trigger, winner;
  std::vector<Bid> bids;
  std::vector<Exclusion> excluded;
};
struct TransitionRecord {
  double time = 0.0;
  std::string from, to, reason;
};
struct PhaseRecord {
  double time = 0.0;
  std::string controller, phase;
};
struct GoalRecord {
  double time = 0.0;
  std::string goal;
};

struct Slot {
  Instance<Controller> controller;
  std::string conditionsFile;
  uint64_t seed = 0;
  double bannedUntil = -1.0;
};

class Supervisor : public Actuator {
 public:
  void configure(const Params& p) override {
    controllersNode_ = p.node("controllers");
    if (!controllersNode_.IsSequence())
      throw SceneError(p.where("controllers"), "expected a list of controllers, e.g. [{type: balance, conditions: "
                                               "../controllers/balance.yaml}]");
    defaultName_ = p.getString("default");
    immediateFailure_ = p.getDouble("immediate_failure");
    banTime_ = p.getDouble("ban_time");
    goalBoost_ = p.getDouble("goal_boost");
    limits_ = p.getBool("joint_limits");
    spring_.stiffness = p.getDouble("limit_stiffness");
    spring_.exponent = p.getDouble("limit_exponent");
    spring_.damping = p.getDouble("limit_damping");
    pluginPath_ = p.getStrings("plugin_path");
    notGround_ = p.getStrings("not_ground");
    timelineFile_ = p.getString("timeline_file");
    logBids_ = p.getBool("log_bids");
  }

  void init(World& world) override {
    world_ = &world;
    if (systems.size() != 1 || !systems[0]->model())
      throw SceneError(params().where("systems"), "supervisor '" + name() + "' needs exactly one character (an "
                                                  "articulated system) in 'systems'");
    system_ = systems[0];
    const ModelDescription& model = *system_->model();

    // The shared sensors of this character.
    SensorMapping mapping;
    mapping.notGround = notGround_;
    sensors_ = std::make_unique<SensorState>(SensorConfig::fromModel(model, mapping));
    sensors_->update(world, *system_, world.time());

    // Servos and limits.
    output_ = ControlOutput(model);
    servos_ = PdServos(model);
    if (servos_.channels().size() != output_.size())
      throw Error("supervisor '" + name() + "': servo channels and controller outputs disagree");
    for (size_t i = 0; i < output_.size(); ++i)
      if (servos_.channels()[i].name != output_[i].name)
        throw Error("supervisor '" + name() + "': channel " + std::to_string(i) + " is '" + servos_.channels()[i].name +
                    "' for the servos and '" + output_[i].name + "' for the controllers");
    limited_ = joint_limits::limitedDofs(model);

    loadControllerLibraries(world);
    createControllers(world);
    registerVerbs(world);
  }

  void shutdown(World& world) override {
    if (!timelineFile_.empty()) {
      try {
        writeTimelineJson(timelineFile_);
      } catch (const std::exception& e) {
        world.log("error", name(), e.what());
      }
    }
    world.commands().remove(name());
  }

  void control(World& world) override {
    const double t = world.time();
    sensors_->update(world, *system_, t);
    // At most three rounds: a controller that ends in its step hands over in the same step.
    for (int round = 0; round < 3; ++round) {
      if (active_ >= 0 && !isDefault(active_) && !ended_) checkActive(t);
      if (active_ < 0 || isDefault(active_) || ended_ || goalChanged_) runBid(t);
      if (active_ < 0) break;
      Controller& c = *slots_[static_cast<size_t>(active_)].controller;
      output_.clearTorques();
      const ControlStatus status = c.step(context(active_), output_);
      logPhase(t);
      if (!outputFinite()) {
        output_.resetToDefaults();
        end(t, ControlStatus::Failed, "its output is not finite (NaN or infinity)");
        continue;
      }
      if (status == ControlStatus::Nominal) break;
      end(t, status, std::string("step() reported ") + controlStatusName(status) +
                         (c.phase().empty() ? "" : " in phase " + c.phase()));
    }
    copyOutputToServos();
  }

  void exert(World&, Stage& stage) override {
    SystemStage* st = stage.find(system_);
    if (!st) return;
    servos_.apply(*st->q, *st->v, *st->tau);
    if (limits_)
      for (const joint_limits::LimitedDof& d : limited_)
        (*st->tau)[d.v] += joint_limits::exponentialSpringTorque(spring_, (*st->q)[d.q], (*st->v)[d.v], d.lower, d.upper);
  }

  // --- goals (console and timeline) ---
  // Sets the goal if one of this supervisor's controllers answers `goal.word` (or it is none).
  bool setGoal(const Goal& goal) {
    if (!goal.none() && !knowsGoal(goal.word)) return false;
    goal_ = goal;
    goalChanged_ = true;
    record(GoalRecord{world_->time(), goal_.text()});
    world_->log("goal", name(), "goal: " + goal_.text());
    return true;
  }
  bool knowsGoal(const std::string& word) const {
    return std::any_of(slots_.begin(), slots_.end(), [&](const Slot& s) {
      return std::any_of(s.controller->spec().goals.begin(), s.controller->spec().goals.end(),
                         [&](const GoalSpec& g) { return g.word == word; });
    });
  }
  std::vector<std::string> goalWords() const {
    std::vector<std::string> words;
    for (const Slot& s : slots_)
      for (const GoalSpec& g : s.controller->spec().goals)
        if (std::find(words.begin(), words.end(), g.word) == words.end()) words.push_back(g.word);
    return words;
  }

  // --- the timeline ---
  std::string timelineJson() const {
    std::string j = "{\"supervisor\": " + jsonString(name()) + ", \"system\": " + jsonString(system_->name()) +
                    ", \"controllers\": [";
    for (size_t i = 0; i < slots_.size(); ++i) j += (i ? ", " : "") + jsonString(slots_[i].controller->name());
    j += "], \"default\": " + jsonString(slots_[static_cast<size_t>(default_)].controller->name());
    j += ",\n  \"transitions\": [";
    for (size_t i = 0; i < transitions_.size(); ++i) {
      const TransitionRecord& r = transitions_[i];
      j += std::string(i ? "," : "") + "\n    {\"time\": " + format("%.6g", r.time) + ", \"from\": " + jsonString(r.from) +
           ", \"to\": " + jsonString(r.to) + ", \"reason\": " + jsonString(r.reason) + "}";
    }
    j += "],\n  \"bids\": [";
    for (size_t i = 0; i < bids_.size(); ++i) {
      const BidRecord& b = bids_[i];
      j += std::string(i ? "," : "") + "\n    {\"time\": " + format("%.6g", b.time) + ", \"goal\": " + jsonString(b.goal) +
           ", \"trigger\": " + jsonString(b.trigger) + ", \"winner\": " + jsonString(b.winner) + ", \"bids\": [";
      for (size_t k = 0; k < b.bids.size(); ++k)
        j += std::string(k ? ", " : "") + "{\"controller\": " + jsonString(b.bids[k].controller) +
             ", \"priority\": " + format("%.6g", b.bids[k].priority) + "}";
      j += "], \"excluded\": [";
      for (size_t k = 0; k < b.excluded.size(); ++k)
        j += std::string(k ? ", " : "") + "{\"controller\": " + jsonString(b.excluded[k].controller) +
             ", \"why\": " + jsonString(b.excluded[k].why) + "}";
      j += "]}";
    }
    j += "],\n  \"phases\": [";
    for (size_t i = 0; i < phases_.size(); ++i)
      j += std::string(i ? "," : "") + "\n    {\"time\": " + format("%.6g", phases_[i].time) +
           ", \"controller\": " + jsonString(phases_[i].controller) + ", \"phase\": " + jsonString(phases_[i].phase) + "}";
    j += "],\n  \"goals\": [";
    for (size_t i = 0; i < goals_.size(); ++i)
      j += std::string(i ? "," : "") + "\n    {\"time\": " + format("%.6g", goals_[i].time) +
           ", \"goal\": " + jsonString(goals_[i].goal) + "}";
    j += "]}";
    return j;
  }

  // Writes {"supervisors": [this]}; the `timeline` verb writes every supervisor of the world.
  void writeTimelineJson(const std::string& path) const { writeJsonFile(path, "{\"supervisors\": [\n  " + timelineJson() + "\n]}\n"); }

  static void writeJsonFile(const std::string& path, const std::string& text) {
    std::ofstream out(path);
    if (!out) throw Error("cannot write the timeline to '" + path + "'");
    out << text;
    if (!out) throw Error("writing the timeline to '" + path + "' failed");
  }

 private:
  bool isDefault(int i) const { return i == default_; }
  Controller& at(int i) { return *slots_[static_cast<size_t>(i)].controller; }

  ControlContext context(int i) {
    const double t = world_->time();
    return ControlContext{*world_,
                          *system_,
                          *system_->model(),
                          sensors_->sensors(),
                          sensors_->config(),
                          goal_,
                          name(),
                          t,
                          i == active_ ? t - activeStart_ : 0.0,
                          world_->settings().controlStep,
                          slots_[static_cast<size_t>(i)].seed};
  }

  // --- set up ---


  fs::path sceneDir() const {
    return world_->sceneDir.empty() ? fs::current_path() : fs::path(world_->sceneDir);
  }
  std::string resolve(const std::string& p) const {
    const fs::path path(p);
    return (path.is_absolute() ? path : sceneDir() / path).lexically_normal().string();
  }

  void loadControllerLibraries(World& world) {
    std::vector<std::string> folders;
    for (const auto& f : pluginPath_) folders.push_back(resolve(f));
    registry_.loadFolders(folders);
    if (!world.sceneFile.empty() && fs::is_regular_file(world.sceneFile)) {
      loadScenePlugins(registry_, world.sceneFile);
    } else {
      folders = {(sceneDir() / "plugins").string()};
      for (auto& f : defaultPluginFolders()) folders.push_back(f);
      registry_.loadFolders(folders);
    }
  }

  Instance<Controller> createController(const std::string& type, const Location& where) {
    const TypeEntry* entry = registry_.find(Kind::Actuator, type);
    if (!entry) {
      std::vector<std::string> known;
      for (const TypeEntry* e : registry_.types(Kind::Actuator)) known.push_back(e->name);
      std::string folders;
      for (const auto& f : registry_.searchedFolders()) folders += "\n  " + f;
      throw SceneError(where, "unknown controller type '" + type + "'" + didYouMean(type, known) +
                                  "; plugin folders searched:" + folders);
    }
    Instance<Object> o = registry_.create(Kind::Actuator, type);
    auto* c = dynamic_cast<Controller*>(o.get());
    if (!c)
      throw SceneError(where, "actuator type '" + type + "' (" + entry->origin + ") is not a controller (it does not "
                                                                                 "derive from stuntman::Controller)");
    if (c->controllerApiVersion() != STUNTMAN_CONTROLLER_API_VERSION || c->controllerBaseSize() != sizeof(Controller))
      throw SceneError(where, "controller type '" + type + "' (" + entry->origin + ") was built for controller API " +
                                  std::to_string(c->controllerApiVersion()) + " (base size " +
                                  std::to_string(c->controllerBaseSize()) + "), this supervisor has " +
                                  std::to_string(STUNTMAN_CONTROLLER_API_VERSION) + " (base size " +
                                  std::to_string(sizeof(Controller)) + "): rebuild it");
    InstanceDeleter d = o.get_deleter();
    o.release();
    return Instance<Controller>(c, d);
  }

  static YAML::Node loadYamlFile(const std::string& path, const Location& where) {
    if (!fs::is_regular_file(path)) throw SceneError(where, "no controller file '" + path + "'");
    try {
      return YAML::LoadFile(path);
    } catch (const YAML::Exception& e) {
      throw SceneError(Location{path, e.mark.line + 1, e.mark.column + 1, ""}, "YAML syntax error: " + e.msg);
    }
  }

  Location entryLocation(const YAML::Node& n, const std::string& key) const {
    const YAML::Mark m = n.Mark();
    return Location{params().file(), m.line >= 0 ? m.line + 1 : 0, m.column >= 0 ? m.column + 1 : 0,
                    params().keyPath() + ".controllers" + key};
  }

  // One controller from its entry (type, name, conditions, params) or a bare type name.
  void addController(World& world, const YAML::Node& e, const std::string& key) {
    const Location where = entryLocation(e, key);
    std::string type, ctrlName, file;
    if (e.IsScalar()) {
      type = e.Scalar();
    } else if (e.IsMap()) {
      static const std::vector<std::string> kKeys{"type", "name", "conditions", "params"};
      for (const auto& kv : e) {
        const std::string k = kv.first.Scalar();
        if (std::find(kKeys.begin(), kKeys.end(), k) == kKeys.end())
          throw SceneError(entryLocation(kv.first, key + "." + k), "unknown key '" + k + "'" + didYouMean(k, kKeys) +
                                                                      "; a controller entry has type, name, conditions, params");
      }
      if (!e["type"]) throw SceneError(where, "a controller entry needs a 'type'");
      type = e["type"].Scalar();
      if (e["name"]) ctrlName = e["name"].Scalar();
      if (e["conditions"]) file = resolve(e["conditions"].Scalar());
    } else {
      throw SceneError(where, "expected a controller type name or {type: T, conditions: FILE, name: N, params: {...}}");
    }
    if (ctrlName.empty()) ctrlName = type;
    // (yaml-cpp: a missing key of a const node may be copied, never assigned.)
    const YAML::Node entryParams = e.IsMap() ? e["params"] : YAML::Node();
    for (const Slot& s : slots_)
      if (s.controller->name() == ctrlName)
        throw SceneError(where, "two controllers are named '" + ctrlName + "': give one a 'name'");

    Slot slot;
    slot.controller = createController(type, where);
    slot.conditionsFile = file;
    Controller& c = *slot.controller;
    const YAML::Node spec = file.empty() ? YAML::Node() : loadYamlFile(file, entryLocation(e["conditions"], key + ".conditions"));

    // Parameters: the file's `params`, then the entry's, each checked where it was written.
    const TypeEntry* te = registry_.find(Kind::Actuator, type);
    YAML::Node merged(YAML::NodeType::Map);
    if (spec.IsMap() && spec["params"]) {
      Params::check(spec["params"], te->params, file, "params");
      for (const auto& kv : spec["params"]) merged[kv.first.Scalar()] = kv.second;
    }
    if (entryParams) {
      Params::check(entryParams, te->params, params().file(), where.keyPath + ".params");
      for (const auto& kv : entryParams) merged[kv.first.Scalar()] = kv.second;
    }
    const Params p = Params::check(merged, te->params, params().file(), where.keyPath + ".params");
    c.setIdentity(ctrlName, type);
    c.setParams(p);
    c.systems = systems;
    try {
      c.configure(p);
      c.loadSpec(spec, file, sensors_->config());
    } catch (const Error&) {
      throw;
    } catch (const std::exception& ex) {
      throw SceneError(where, "controller '" + ctrlName + "' (" + type + "): " + ex.what());
    }
    slot.seed = mixSeed(world.settings().seed, (name() + "/" + ctrlName).c_str());
    slots_.push_back(std::move(slot));
  }

  void createControllers(World& world) {
    for (size_t i = 0; i < controllersNode_.size(); ++i)
      addController(world, controllersNode_[i], "[" + std::to_string(i) + "]");
    // The default controller: a listed one by name, else created from its type.
    default_ = -1;
    for (size_t i = 0; i < slots_.size(); ++i)
      if (slots_[i].controller->name() == defaultName_) default_ = static_cast<int>(i);
    if (default_ < 0) {
      addController(world, YAML::Node(defaultName_), "(default)");
      default_ = static_cast<int>(slots_.size()) - 1;
    }
    // Setup with the character known.
    for (size_t i = 0; i < slots_.size(); ++i) {
      Controller& c = *slots_[i].controller;
      try {
        c.setup(context(static_cast<int>(i)), output_);
      } catch (const Error&) {
        throw;
      } catch (const std::exception& ex) {
        throw Error("supervisor '" + name() + "': controller '" + c.name() + "' (" + c.typeName() +
                    ") failed to set up: " + ex.what());
      }
    }
  }

  // --- console verbs ---
  static std::vector<Supervisor*> supervisorsOf(World& w) {
    std::vector<Supervisor*> out;
    for (const auto& a : w.actuators())
      if (auto* s = dynamic_cast<Supervisor*>(a.get())) out.push_back(s);
    return out;
  }

  static void dispatchGoal(World& w, const Goal& goal) {
    bool known = goal.none();
    for (Supervisor* s : supervisorsOf(w)) known = s->setGoal(goal) || known;
    if (known) return;
    std::vector<std::string> words;
    for (Supervisor* s : supervisorsOf(w))
      for (const auto& word : s->goalWords()) words.push_back(word);
    std::string list;
    for (const auto& word : words) list += (list.empty() ? "" : ", ") + word;
    throw CommandError("no controller answers the goal '" + goal.word + "'" + didYouMean(goal.word, words) +
                       (list.empty() ? "; no controller has goals" : "; goals: " + list));
  }

  void addVerb(World& world, CommandSpec spec) {
    if (const CommandSpec* taken = world.commands().find(spec.verb)) {
      if (dynamic_cast<Supervisor*>(world.find(taken->owner))) return;  // another supervisor dispatches it to all
      throw Error("supervisor '" + name() + "': the goal word '" + spec.verb + "' is already a command (of '" +
                  (taken->owner.empty() ? std::string("the core") : taken->owner) + "')");
    }
    spec.owner = name();
    world.commands().add(std::move(spec));
  }

  void registerVerbs(World& world) {
    // One verb per goal word: `sit`, `walk 5`, `dive 30`.
    for (const Slot& s : slots_) {
      for (const GoalSpec& g : s.controller->spec().goals) {
        const std::string word = g.word;
        addVerb(world, {word, g.args, g.help + " (goal of " + s.controller->name() + ")", "",
                        [word](World& w, const Command& c) {
                          std::vector<std::string> words{word};
                          words.insert(words.end(), c.args.begin(), c.args.end());
                          dispatchGoal(w, Goal::parse(words));
                        }});
      }
    }
    addVerb(world, {"goal", {{"word", ArgType::Word}, {"args", ArgType::Rest, true}},
                    "set the characters' goal: goal WORD [ARGS] (e.g. goal walk 5), or goal none", "",
                    [](World& w, const Command& c) {
                      if (c.word(0) != "none" && w.commands().find(c.word(0)) && !c.args.empty()) {
                        // Check the arguments against the goal word's own verb: `goal walk five` is refused.
                        std::string line = c.word(0);
                        for (size_t i = 1; i < c.args.size(); ++i) line += " \"" + c.args[i] + "\"";
                        w.commands().parse(line);
                      }
                      dispatchGoal(w, Goal::parse(c.args));
                    }});
    addVerb(world, {"timeline", {{"file", ArgType::Word}},
                    "write every supervisor's bids, transitions and phases as JSON to FILE", "",
                    [](World& w, const Command& c) {
                      std::string text = "{\"supervisors\": [";
                      const auto all = supervisorsOf(w);
                      for (size_t i = 0; i < all.size(); ++i) text += std::string(i ? "," : "") + "\n  " + all[i]->timelineJson();
                      writeJsonFile(c.word(0), text + "\n]}\n");
                      w.log("timeline", "console", "wrote " + c.word(0));
                    }});
  }

  // --- the loop ---
  void checkActive(double t) {
    Controller& c = at(active_);
    const ControlContext ctx = context(active_);
    c.updateValues(ctx);
    std::string why;
    if (!c.checkExpected(ctx, &why)) {
      end(t, ControlStatus::Failed, why);
      return;
    }
    if (!c.checkPostconditions(ctx, &why)) return;
    if (!c.spec().continueOnSuccess) {
      end(t, ControlStatus::Succeeded, why);
    } else if (!atGoal_) {
      // `on_success: continue`: the controller holds its goal state (§5.1, the robot sits "and
      // stays there"); logged the first time O holds in each activity.
      atGoal_ = true;
      log("status", c.name() + " reached its post-conditions and holds (" + why + ")");
    }
  }

  void end(double t, ControlStatus status, const std::string& why) {
    Slot& slot = slots_[static_cast<size_t>(active_)];
    Controller& c = *slot.controller;
    c.stop(context(active_), status);
    ended_ = true;
    endReason_ = c.name() + " " + controlStatusName(status) + " (" + why + ")";
    if (status == ControlStatus::Failed && t - activeStart_ <= immediateFailure_ + 1e-9 && !isDefault(active_)) {
      // Footnote 2 of §2: no endless loop of a controller that bids and fails at once.
      slot.bannedUntil = t + banTime_;
      log("bid", c.name() + " failed " + format("%.3g", t - activeStart_) + " s after winning: it may not bid until t = " +
                     format("%.4g", slot.bannedUntil) + " s");
    }
    if (status == ControlStatus::Succeeded && c.spec().answers(goal_)) {
      // A goal is consumed by the controller that reaches it.
      log("goal", "goal '" + goal_.text() + "' reached by " + c.name() + "; goal: none");
      goal_ = Goal{};
      record(GoalRecord{t, "none"});
    }
  }

  void runBid(double t) {
    BidRecord rec;
    rec.time = t;
    rec.goal = goal_.text();
    rec.trigger = ended_ ? endReason_ : goalChanged_ ? "goal: " + goal_.text() : active_ < 0 ? "start" : "default active";
    int winner = -1;
    double best = -std::numeric_limits<double>::infinity();
    for (size_t i = 0; i < slots_.size(); ++i) {
      const int idx = static_cast<int>(i);
      if (isDefault(idx)) continue;
      Slot& s = slots_[i];
      Controller& c = *s.controller;
      const bool answers = c.spec().answers(goal_);
      if (s.bannedUntil > t) {
        rec.excluded.push_back({c.name(), "banned until t = " + format("%.4g", s.bannedUntil) + " s (failed at once)"});
        continue;
      }
      if (!c.spec().autonomous && !answers) {
        rec.excluded.push_back({c.name(), "voluntary, the goal is '" + goal_.text() + "'"});
        continue;
      }
      const ControlContext ctx = context(idx);
      c.updateValues(ctx);
      std::string why;
      if (!c.checkPreconditions(ctx, &why)) {
        rec.excluded.push_back({c.name(), why});
        continue;
      }
      const double priority = c.priority(ctx) + (answers ? goalBoost_ : 0.0);
      rec.bids.push_back({c.name(), priority});
      if (priority > best) {
        best = priority;
        winner = idx;
      }
    }
    if (winner < 0) winner = default_;
    rec.winner = at(winner).name();
    const bool restart = winner != active_ || ended_;
    const std::string trigger = rec.trigger;
    logBid(rec);
    goalChanged_ = false;
    if (restart) activate(t, winner, trigger + "; " + (winner == default_ && rec.bids.empty()
                                                            ? std::string("nobody bids")
                                                            : "won the bid with " + format("%.4g", best)));
  }

  void activate(double t, int winner, const std::string& reason) {
    const std::string from = active_ >= 0 ? at(active_).name() : "none";
    if (active_ >= 0 && !ended_) at(active_).stop(context(active_), ControlStatus::Nominal);
    active_ = winner;
    activeStart_ = t;
    ended_ = false;
    atGoal_ = false;
    sensors_->startController(t);
    Controller& c = at(winner);
    c.beginActivity(t);
    c.start(context(winner), output_);
    transitions_.push_back({t, from, c.name(), reason});
    log("transition", from + " -> " + c.name() + ": " + reason);
    lastPhase_.clear();
    logPhase(t);
  }

  void logBid(const BidRecord& rec) {
    // The same bid again (the default holding, nobody bidding for the same reasons) is not news.
    std::string key = rec.winner + "|" + rec.goal;
    for (const Bid& b : rec.bids) key += "|" + b.controller + format("=%.6g", b.priority);
    for (const Exclusion& e : rec.excluded) key += "|" + e.controller + ":" + withoutValues(e.why);
    if (key == lastBidKey_) return;
    lastBidKey_ = key;
    bids_.push_back(rec);
    if (!logBids_) return;
    std::string text = "goal " + rec.goal + "; ";
    if (rec.bids.empty()) text += "no bids";
    for (size_t i = 0; i < rec.bids.size(); ++i)
      text += (i ? ", " : "bids: ") + rec.bids[i].controller + " " + format("%.4g", rec.bids[i].priority);
    for (size_t i = 0; i < rec.excluded.size(); ++i)
      text += (i ? "; " : "; out: ") + rec.excluded[i].controller + " [" + rec.excluded[i].why + "]";
    text += "; winner: " + rec.winner;
    log("bid", text);
  }

  void logPhase(double t) {
    if (active_ < 0) return;
    const Controller& c = at(active_);
    if (c.phase() == lastPhase_) return;
    lastPhase_ = c.phase();
    if (lastPhase_.empty()) return;
    phases_.push_back({t, c.name(), lastPhase_});
    log("phase", c.name() + ": " + lastPhase_);
  }

  void log(const std::string& category, const std::string& text) { world_->log(category, name(), text); }
  void record(GoalRecord g) { goals_.push_back(std::move(g)); }

  bool outputFinite() const {
    for (size_t i = 0; i < output_.size(); ++i) {
      const DofCommand& d = output_[i];
      if (!std::isfinite(d.target) || !std::isfinite(d.kp) || !std::isfinite(d.kd) || !std::isfinite(d.torque)) return false;
    }
    return true;
  }

  void copyOutputToServos() {
    auto& ch = servos_.channels();
    for (size_t i = 0; i < output_.size(); ++i) {
      const DofCommand& d = output_[i];
      ch[i].target = d.target;
      ch[i].kp = d.servo ? d.kp : 0.0;
      ch[i].kd = d.servo ? d.kd : 0.0;
      ch[i].feedForward = d.torque;
      ch[i].active = true;
    }
  }

  // Parameters.
  YAML::Node controllersNode_;
  std::string defaultName_;
  double immediateFailure_ = 0.05, banTime_ = 1.0, goalBoost_ = 10.0;
  bool limits_ = true, logBids_ = true;
  joint_limits::ExponentialSpringSettings spring_;
  std::vector<std::string> pluginPath_, notGround_;
  std::string timelineFile_;

  // The character and its controllers (the registry outlives the instances it created).
  World* world_ = nullptr;
  System* system_ = nullptr;
  std::unique_ptr<SensorState> sensors_;
  Registry registry_;
  std::vector<Slot> slots_;
  int default_ = -1;

  // The loop's state.
  Goal goal_;
  bool goalChanged_ = false;
  int active_ = -1;
  double activeStart_ = 0.0;
  bool ended_ = false, atGoal_ = false;
  std::string endReason_, lastPhase_, lastBidKey_;
  ControlOutput output_;
  PdServos servos_;
  std::vector<joint_limits::LimitedDof> limited_;

  // The timeline.
  std::vector<BidRecord> bids_;
  std::vector<TransitionRecord> transitions_;
  std::vector<PhaseRecord> phases_;
  std::vector<GoalRecord> goals_;
};

}  // namespace

}  // namespace stuntman

STUNTMAN_PLUGIN("stuntman-supervisor", "0.1.0",
                STUNTMAN_TYPE(Actuator, "supervisor", stuntman::Supervisor, stuntman::kParams,
                              "composes a character's controllers: bids on P, E and O (Faloutsos et al. 2001, §2)"))
