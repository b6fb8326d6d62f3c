// `stuntman sweep`: the robustness report of issue 8. For each row of a sweep file (a scene, the
// controller that must succeed there, and how to randomize the start), N seeded runs at each
// ground friction; the success rate, the most common reason of failure and the real-time factor.
//
// One run: the row's scene YAML is loaded with yaml-cpp and perturbed before the world is built —
//   - every rotational DOF of the row's system gets uniform noise of ±joint_noise rad around the
//     angle the unperturbed scene starts it at (clamped to the DOF's limits; the root stays);
//   - the root gets uniform noise of ±velocity_noise m/s (x, y) and ±angular_noise rad/s (z);
//   - every ground_contact actuator gets the friction of the column;
//   - timeline events whose verb is in `drop` are removed, those named in `replace` get a template
//     instead (at their own time), and the row's `events` are added; templates expand {a..b} to a
//     uniform number in [a, b], {x|y|z} to one of the words and {ground a..b} to a horizontal
//     vector "X 0 Z" of length uniform in [a, b] and direction uniform over the circle (a push
//     from any side: `push pelvis {ground 3000..5000} 0.005`);
// and the world is loaded from that text (loadSceneText) with the run's seed as world seed.
// Randomness: a std::mt19937_64 per run, seeded from (sweep seed, row name, run index) — the same
// starts at every friction, independent of --jobs and of which rows are selected.
//
// Success (`success:` of the row), read from the supervisor's log (World::logEntries()):
//   succeeded  the controller's first activity ends with "<c> succeeded" (O reached; its E holds
//              the time limit) or, for `on_success: continue`, "<c> reached its post-conditions";
//   holds      the controller is activated, reaches O at least once and neither fails nor hands
//              over until the end of the run (balance);
//   rest       the run ends without divergence with every |v_i| of the system below rest_speed
//              (the default controller relaxing a lying robot);
//   order      the supervisor's transitions come in the row's `order` (filtered as
//              tests/actuators/controllers/robot/sequence/sequence_test.cpp does).
// A run in which every bid had the controller out on a P condition never started inside its P
// region (a push the balance controller took without a step): it is reported beside the rate
// ("+2 outside P") and not counted in it, as is one that diverged before its P ever held. A run stops as soon as its outcome is known. Failure reasons are the supervisor's "X failed (E:
// ...)" without values, "not activated (P: why it was out of the bid)", "O not reached by the end",
// "diverged", or the first out-of-order transition.
#include "cli.hpp"

#include "stuntman/error.hpp"
#include "stuntman/scene.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <random>
#include <sstream>
#include <thread>

namespace stuntman::cli {

namespace {

namespace fs = std::filesystem;

enum class SuccessMode { Succeeded, Holds, Rest, Order };

struct EventTemplate {
  std::string at, what;
};

struct Row {
  std::string name, scene, controller, system = "robot";
  SuccessMode mode = SuccessMode::Succeeded;
  double duration = 0.0;  // 0 = the scene's
  double jointNoise = 0.0, velocityNoise = 0.0, angularNoise = 0.0, restSpeed = 0.05;
  int runs = 0;  // 0 = the sweep's; capped by --runs
  std::vector<std::string> drop;
  std::vector<EventTemplate> events;
  std::map<std::string, std::string> replace;  // scene command -> template, at the scene's time
  std::vector<std::string> order;
};

struct Spec {
  std::string file;
  int runs = 100;
  uint64_t seed = 1;
  std::vector<double> frictions{0.4, 0.6, 1.0};
  std::string speedScene;
  std::vector<Row> rows;
};

// --- the sweep file ---

Location where(const std::string& file, const YAML::Node& n, const std::string& key) {
  return Location{file, n.Mark().line + 1, n.Mark().column + 1, key};
}

void checkKeys(const std::string& file, const YAML::Node& map, const std::string& path,
               const std::vector<std::string>& known) {
  if (!map.IsMap()) throw SceneError(where(file, map, path), "expected a mapping");
  for (const auto& kv : map) {
    const std::string key = kv.first.as<std::string>();
    if (std::find(known.begin(), known.end(), key) != known.end()) continue;
    std::string list;
    for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
    throw SceneError(where(file, kv.first, path + (path.empty() ? "" : ".") + key),
                     "unknown key '" + key + "'; known keys: " + list);
  }
}

template <class T>
T get(const std::string& file, const YAML::Node& n, const std::string& path, const char* expected) {
  try {
    return n.as<T>();
  } catch (const YAML::Exception&) {
    throw SceneError(where(file, n, path), std::string("expected ") + expected + ", found '" +
                                               (n.IsScalar() ? n.Scalar() : std::string("a non-scalar")) + "'");
  }
}

std::vector<std::string> words(const std::string& file, const YAML::Node& n, const std::string& path) {
  if (!n.IsSequence()) throw SceneError(where(file, n, path), "expected a list of words");
  std::vector<std::string> out;
  for (const auto& w : n) out.push_back(get<std::string>(file, w, path, "a word"));
  return out;
}

// Expands {a..b} (uniform number), {x|y} (one word) and {ground a..b} (a horizontal vector "X 0 Z",
// its length uniform in [a, b], its direction uniform over the circle); with rng == nullptr only
// checks the syntax.
std::string expand(const std::string& text, std::mt19937_64* rng) {
  std::string out;
  size_t i = 0;
  while (i < text.size()) {
    const size_t open = text.find('{', i);
    if (open == std::string::npos) {
      out += text.substr(i);
      break;
    }
    out += text.substr(i, open - i);
    const size_t close = text.find('}', open);
    if (close == std::string::npos) throw Error("unclosed '{' in '" + text + "'");
    std::string body = text.substr(open + 1, close - open - 1);
    const bool ground = body.rfind("ground ", 0) == 0;
    if (ground) body = body.substr(7);
    if (const size_t dots = body.find(".."); dots != std::string::npos) {
      double a = 0, b = 0;
      try {
        a = std::stod(body.substr(0, dots));
        b = std::stod(body.substr(dots + 2));
      } catch (const std::exception&) {
        throw Error("expected {A..B} with numbers A <= B, found '{" + body + "}'");
      }
      if (!(a <= b)) throw Error("expected {A..B} with A <= B, found '{" + body + "}'");
      const double x = rng ? std::uniform_real_distribution<double>(a, b)(*rng) : a;
      char buf[64];
      if (ground) {
        const double angle = rng ? std::uniform_real_distribution<double>(0.0, 6.283185307179586)(*rng) : 0.0;
        std::snprintf(buf, sizeof buf, "%.5g 0 %.5g", x * std::cos(angle), x * std::sin(angle));
      } else {
        std::snprintf(buf, sizeof buf, "%.5g", x);
      }
      out += buf;
    } else if (body.find('|') != std::string::npos) {
      std::vector<std::string> choices;
      std::stringstream ss(body);
      for (std::string c; std::getline(ss, c, '|');) choices.push_back(c);
      out += rng ? choices[std::uniform_int_distribution<size_t>(0, choices.size() - 1)(*rng)] : choices[0];
    } else {
      throw Error("expected {A..B}, {X|Y} or {ground A..B} in '" + text + "', found '{" + (ground ? "ground " : "") + body + "}'");
    }
    i = close + 1;
  }
  return out;
}

Spec loadSpec(const std::string& file) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(file);
  } catch (const YAML::BadFile&) {
    throw SceneError(Location{file, 0, 0, ""}, "cannot open the sweep file");
  } catch (const YAML::Exception& e) {
    throw SceneError(Location{file, e.mark.line + 1, e.mark.column + 1, ""}, e.msg);
  }
  Spec spec;
  spec.file = file;
  checkKeys(file, root, "", {"runs", "seed", "frictions", "speed_scene", "rows"});
  const fs::path dir = fs::path(file).parent_path();
  if (root["runs"]) spec.runs = get<int>(file, root["runs"], "runs", "a whole number");
  if (root["seed"]) spec.seed = get<uint64_t>(file, root["seed"], "seed", "a whole number");
  if (root["frictions"]) {
    spec.frictions.clear();
    if (!root["frictions"].IsSequence()) throw SceneError(where(file, root["frictions"], "frictions"), "expected a list of numbers");
    for (const auto& f : root["frictions"]) spec.frictions.push_back(get<double>(file, f, "frictions", "a number"));
  }
  if (root["speed_scene"]) spec.speedScene = (dir / get<std::string>(file, root["speed_scene"], "speed_scene", "a file")).string();
  const YAML::Node rows = root["rows"];
  if (!rows || !rows.IsSequence() || rows.size() == 0)
    throw SceneError(where(file, rows ? rows : root, "rows"), "expected a non-empty list of rows");
  for (size_t i = 0; i < rows.size(); ++i) {
    const YAML::Node r = rows[i];
    const std::string path = "rows[" + std::to_string(i) + "]";
    checkKeys(file, r, path,
              {"name", "scene", "controller", "system", "success", "duration", "runs", "joint_noise", "velocity_noise",
               "angular_noise", "rest_speed", "drop", "events", "replace", "order"});
    Row row;
    for (const char* required : {"name", "scene", "controller"})
      if (!r[required]) throw SceneError(where(file, r, path), std::string("missing '") + required + "'");
    row.name = get<std::string>(file, r["name"], path + ".name", "a name");
    row.scene = (dir / get<std::string>(file, r["scene"], path + ".scene", "a scene file")).lexically_normal().string();
    if (!fs::exists(row.scene)) throw SceneError(where(file, r["scene"], path + ".scene"), "no such scene file: " + row.scene);
    row.controller = get<std::string>(file, r["controller"], path + ".controller", "a controller name");
    if (r["system"]) row.system = get<std::string>(file, r["system"], path + ".system", "a system name");
    if (r["success"]) {
      const std::string m = get<std::string>(file, r["success"], path + ".success", "a mode");
      if (m == "succeeded") row.mode = SuccessMode::Succeeded;
      else if (m == "holds") row.mode = SuccessMode::Holds;
      else if (m == "rest") row.mode = SuccessMode::Rest;
      else if (m == "order") row.mode = SuccessMode::Order;
      else throw SceneError(where(file, r["success"], path + ".success"), "expected succeeded, holds, rest or order, found '" + m + "'");
    }
    auto number = [&](const char* key, double& out) {
      if (r[key]) out = get<double>(file, r[key], path + "." + key, "a number");
      if (!(out >= 0.0)) throw SceneError(where(file, r[key], path + "." + key), "expected a number >= 0");
    };
    number("duration", row.duration);
    number("joint_noise", row.jointNoise);
    number("velocity_noise", row.velocityNoise);
    number("angular_noise", row.angularNoise);
    number("rest_speed", row.restSpeed);
    if (r["runs"]) row.runs = get<int>(file, r["runs"], path + ".runs", "a whole number");
    if (r["drop"]) row.drop = words(file, r["drop"], path + ".drop");
    if (r["order"]) row.order = words(file, r["order"], path + ".order");
    if (const YAML::Node rep = r["replace"]) {
      if (!rep.IsMap()) throw SceneError(where(file, rep, path + ".replace"), "expected a mapping of scene commands to templates");
      for (const auto& kv : rep) {
        const std::string key = get<std::string>(file, kv.first, path + ".replace", "a command");
        const std::string value = get<std::string>(file, kv.second, path + ".replace." + key, "a command template");
        try {
          expand(value, nullptr);
        } catch (const Error& err) {
          throw SceneError(where(file, kv.second, path + ".replace." + key), err.what());
        }
        row.replace[key] = value;
      }
    }
    if (row.mode == SuccessMode::Order && row.order.empty())
      throw SceneError(where(file, r, path), "success: order needs an 'order' list");
    if (const YAML::Node ev = r["events"]) {
      if (!ev.IsSequence()) throw SceneError(where(file, ev, path + ".events"), "expected a list of {at, do}");
      for (size_t k = 0; k < ev.size(); ++k) {
        const std::string epath = path + ".events[" + std::to_string(k) + "]";
        checkKeys(file, ev[k], epath, {"at", "do"});
        if (!ev[k]["at"] || !ev[k]["do"]) throw SceneError(where(file, ev[k], epath), "an event needs 'at' and 'do'");
        EventTemplate e{get<std::string>(file, ev[k]["at"], epath + ".at", "a time"),
                        get<std::string>(file, ev[k]["do"], epath + ".do", "a command")};
        try {
          std::stod(expand(e.at, nullptr));
          expand(e.what, nullptr);
        } catch (const std::invalid_argument&) {
          throw SceneError(where(file, ev[k]["at"], epath + ".at"), "expected a time or {A..B}, found '" + e.at + "'");
        } catch (const Error& err) {
          throw SceneError(where(file, ev[k], epath), err.what());
        }
        row.events.push_back(e);
      }
    }
    spec.rows.push_back(std::move(row));
  }
  return spec;
}

// --- one run ---

uint64_t splitmix(uint64_t x) {
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

uint64_t fnv(const std::string& s) {
  uint64_t h = 1469598103934665603ull;
  for (const unsigned char c : s) h = (h ^ c) * 1099511628211ull;
  return h;
}

// The rotational DOFs of the row's system and the angles the unperturbed scene starts them at.
struct Dof {
  std::string name;
  double start = 0.0, lower = 0.0, upper = 0.0;
};

// A row prepared once: the scene's YAML, its plugins, and its system's DOFs.
struct PreparedRow {
  const Row* row = nullptr;
  YAML::Node scene;
  Registry registry;
  std::vector<Dof> dofs;
  std::string loadError;  // the scene does not load (a row of the report, not the end of the sweep)
};

void prepare(PreparedRow& p) {
  const Row& row = *p.row;
  p.scene = YAML::LoadFile(row.scene);
  for (const auto& [command, with] : row.replace) {
    bool found = false;
    for (const auto& e : p.scene["timeline"]) found = found || e["do"].as<std::string>() == command;
    if (!found) throw Error(row.scene + ": row '" + row.name + "': replace: no timeline event '" + command + "' in the scene");
  }
  loadScenePlugins(p.registry, row.scene);
  auto world = loadScene(row.scene, p.registry);
  const System* sys = nullptr;
  for (const auto& s : world->systems())
    if (s->name() == row.system) sys = s.get();
  if (!sys || !sys->model()) throw Error(row.scene + ": row '" + row.name + "': no articulated system '" + row.system + "'");
  int iq = 0;
  for (const auto& j : sys->model()->joints) {
    const bool scalar = j.type == JointType::Revolute || j.type == JointType::Rot2 || j.type == JointType::Rot3;
    if (scalar && iq > 0)
      for (size_t k = 0; k < j.dofs.size(); ++k)
        p.dofs.push_back({j.dofs[k].name, sys->q[iq + static_cast<int>(k)], j.dofs[k].lower, j.dofs[k].upper});
    iq += jointPositionCount(j.type);
  }
}

// The perturbed scene text of one run.
std::string perturbedScene(const PreparedRow& p, double friction, std::mt19937_64& rng) {
  const Row& row = *p.row;
  YAML::Node scene = YAML::Clone(p.scene);
  auto uniform = [&](double half) { return half > 0 ? std::uniform_real_distribution<double>(-half, half)(rng) : 0.0; };
  // The system: joint angles and root velocity.
  for (YAML::Node sys : scene["systems"]) {
    if (sys["name"].as<std::string>() != row.system) continue;
    YAML::Node pose(YAML::NodeType::Map);
    for (const Dof& d : p.dofs) pose[d.name] = std::clamp(d.start + uniform(row.jointNoise), d.lower, d.upper);
    sys["pose"] = pose;
    std::vector<double> vel{0, 0, 0}, ang{0, 0, 0};
    if (sys["velocity"]) vel = sys["velocity"].as<std::vector<double>>();
    if (sys["angular_velocity"]) ang = sys["angular_velocity"].as<std::vector<double>>();
    vel[0] += uniform(row.velocityNoise);
    vel[1] += uniform(row.velocityNoise);
    ang[2] += uniform(row.angularNoise);
    sys["velocity"] = vel;
    sys["angular_velocity"] = ang;
  }
  // The ground friction; a push actuator if the row pushes and the scene has none.
  bool hasPush = false;
  for (YAML::Node a : scene["actuators"]) {
    const std::string type = a["type"] ? a["type"].as<std::string>() : "";
    if (type == "ground_contact") a["friction"] = friction;
    hasPush = hasPush || type == "push";
  }
  const bool pushes = std::any_of(row.events.begin(), row.events.end(),
                                  [](const EventTemplate& e) { return e.what.rfind("push ", 0) == 0; });
  if (pushes && !hasPush) {
    YAML::Node push;
    push["name"] = "sweep_push";
    push["type"] = "push";
    push["systems"].push_back(row.system);
    scene["actuators"].push_back(push);
  }
  // The timeline: drop, add, sort.
  std::vector<std::pair<double, std::string>> events;
  if (scene["timeline"])
    for (const auto& e : scene["timeline"]) {
      std::string what = e["do"].as<std::string>();
      if (const auto rep = row.replace.find(what); rep != row.replace.end()) what = expand(rep->second, &rng);
      const std::string verb = what.substr(0, what.find(' '));
      if (std::find(row.drop.begin(), row.drop.end(), verb) == row.drop.end()) events.emplace_back(e["at"].as<double>(), what);
    }
  for (const EventTemplate& e : row.events) {
    const double at = std::stod(expand(e.at, &rng));
    events.emplace_back(at, expand(e.what, &rng));
  }
  std::stable_sort(events.begin(), events.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  YAML::Node timeline(YAML::NodeType::Sequence);
  for (const auto& [at, what] : events) {
    YAML::Node e;
    e["at"] = at;
    e["do"] = what;
    timeline.push_back(e);
  }
  scene["timeline"] = timeline;
  YAML::Emitter out;
  out.SetDoublePrecision(17);
  out << scene;
  return out.c_str();
}

struct Outcome {
  bool success = false;
  bool error = false;  // the run did not load (not the controller's failure: not counted)
  // The run never entered the controller's P (a succeeded/holds row): every bid of the run had it
  // out on a P condition, e.g. a push the balance controller took without a step. Not a start
  // inside P: reported beside the rate, not counted in it.
  bool outsideP = false;
  std::string reason;  // of a failure
  double simulated = 0.0, wall = 0.0;
  std::string story;   // the run's commands and transitions, kept for --verbose failures
};

// "E: com.speed < 0.3 (com.speed = 0.41)" -> "E: com.speed < 0.3".
std::string withoutValues(std::string why) {
  while (!why.empty() && why.back() == ')') {
    const size_t open = why.rfind(" (");
    if (open == std::string::npos || why.find('=', open) == std::string::npos) break;
    why = why.substr(0, open);
  }
  // "X failed (E: c (c = 1))" loses its own ')' with the values: close what is still open.
  const auto opened = std::count(why.begin(), why.end(), '('), closed = std::count(why.begin(), why.end(), ')');
  return why + std::string(static_cast<size_t>(std::max<std::ptrdiff_t>(0, opened - closed)), ')');
}

struct TransitionLine {
  double time;
  std::string from, to, reason;
};

// Reads the supervisor's log as the run goes and says when the outcome is known.
class Judge {
 public:
  explicit Judge(const Row& row) : row_(row) {}

  // Reads the new log entries; returns true when the outcome is decided.
  bool read(const World& world) {
    const auto& log = world.logEntries();
    for (; next_ < log.size(); ++next_) {
      const LogEntry& e = log[next_];
      if (e.category == "transition") readTransition(e);
      else if (e.category == "status" && active_ && e.text.rfind(row_.controller + " reached its post-conditions", 0) == 0)
        reachedO_ = true;
      else if (e.category == "bid" && !activated_) readBid(e);
      if (decided_) return true;
    }
    if (row_.mode == SuccessMode::Succeeded && reachedO_) return decide(true, "");
    if (row_.mode == SuccessMode::Order) return judgeOrder(world.time(), false);
    return false;
  }

  // At the end of the run (or on divergence).
  Outcome finish(const World& world, StepStatus status) {
    if (decided_) return outcome_;
    if (status != StepStatus::Ok) {
      // Before the controller's P ever held (another controller's stint diverged): not a start
      // inside its P, so outside P like a run it never bid in; in an order row, a failure.
      const bool beforeP = row_.mode != SuccessMode::Order && row_.mode != SuccessMode::Rest && !activated_ && !inP_;
      decide(false, beforeP ? "diverged before its P held" : "diverged");
      outcome_.outsideP = beforeP;
      return outcome_;
    }
    switch (row_.mode) {
      case SuccessMode::Succeeded:
        decide(false, activated_ ? "O not reached by the end of the run" : notActivated());
        outcome_.outsideP = !activated_ && !inP_;
        break;
      case SuccessMode::Holds:
        if (!activated_) decide(false, notActivated()), outcome_.outsideP = !inP_;
        else if (!reachedO_) decide(false, "O not reached by the end of the run");
        else decide(true, "");
        break;
      case SuccessMode::Rest: {
        double vmax = 0.0;
        for (const auto& s : world.systems())
          if (s->name() == row_.system) vmax = s->v.cwiseAbs().maxCoeff();
        decide(vmax < row_.restSpeed, "still moving at the end (max |v_i| >= rest_speed)");
        break;
      }
      case SuccessMode::Order:
        judgeOrder(world.time(), true);
        break;
    }
    return outcome_;
  }

 private:
  bool decide(bool success, const std::string& reason) {
    decided_ = true;
    outcome_.success = success;
    outcome_.reason = success ? "" : reason;
    return true;
  }

  std::string notActivated() const {
    if (lastExclusion_.empty()) return "not activated";
    const std::string why = withoutValues(lastExclusion_);
    return "not activated (" + (why.rfind("P: ", 0) == 0 ? why : "P: " + why) + ")";
  }

  void readBid(const LogEntry& e) {
    // "...; out: a [why]; b [why]; winner: w": keep why the row's controller was out. (Other lines
    // of the category, e.g. "X failed 0.01 s after winning: it may not bid until ...", list no bid.)
    if (e.text.find("winner: ") == std::string::npos) return;
    const std::string key = " " + row_.controller + " [";
    const size_t at = e.text.find(key);
    if (at == std::string::npos) {
      inP_ = true;  // in the bid (it lost, or bid nothing in this state): P held
      return;
    }
    const size_t close = e.text.find("]; ", at);
    const size_t end = close == std::string::npos ? e.text.rfind(']') : close;
    if (end != std::string::npos && end > at + key.size()) lastExclusion_ = e.text.substr(at + key.size(), end - at - key.size());
    if (lastExclusion_.rfind("P: ", 0) != 0) inP_ = true;  // out for another reason (voluntary, ...)
  }

  void readTransition(const LogEntry& e) {
    const size_t arrow = e.text.find(" -> ");
    const size_t colon = e.text.find(": ", arrow == std::string::npos ? 0 : arrow);
    if (arrow == std::string::npos || colon == std::string::npos) return;
    TransitionLine t{e.time, e.text.substr(0, arrow), e.text.substr(arrow + 4, colon - arrow - 4), e.text.substr(colon + 2)};
    transitions_.push_back(t);
    if (row_.mode == SuccessMode::Order || row_.mode == SuccessMode::Rest) return;
    const std::string& c = row_.controller;
    if (active_ && t.from == c) {
      active_ = false;
      // The reason starts with "c succeeded (why)" or "c failed (why)", then "; <how the bid went>".
      const std::string ended = t.reason.substr(0, t.reason.rfind("; "));
      if (ended.rfind(c + " succeeded", 0) == 0) {
        if (row_.mode == SuccessMode::Succeeded) decide(true, "");
        else decide(false, "handed over after O (" + t.to + ")");
      } else if (ended.rfind(c + " failed (", 0) == 0) {
        const std::string why = ended.substr(c.size() + 9, ended.size() - c.size() - 10);
        decide(false, withoutValues(why));
      } else {
        decide(false, "interrupted by " + t.to + " (" + ended + ")");
      }
    }
    if (t.to == c && !decided_) {
      activated_ = active_ = true;
    }
  }

  // The order of the transitions as the sequence test counts them; `final` at the end of the run.
  bool judgeOrder(double now, bool final) {
    std::vector<std::string> order;
    std::vector<std::string> why;  // the reason of the transition that added each entry
    for (size_t i = 0; i < transitions_.size(); ++i) {
      const TransitionLine& t = transitions_[i];
      const bool last = i + 1 == transitions_.size();
      const double until = last ? now : transitions_[i + 1].time;
      if (t.to == "default" && until - t.time < 0.5) {
        if (last && !final) break;  // not known yet whether this default stint counts
        continue;
      }
      if (order.empty() && t.to == "default") continue;
      if (!order.empty() && order.back() == t.to) continue;
      order.push_back(t.to);
      why.push_back(t.reason.substr(0, t.reason.rfind("; ")));
    }
    // An entry "name?" of the expected order may be missing (a fall that lands face down skips the
    // roll-over): the stints match when some choice of the optional entries makes them equal.
    const std::vector<std::string>& expected = row_.order;
    size_t matched = 0, next = 0;  // the longest matched prefix of the stints, and what it expects next
    const bool whole = matchOrder(order, 0, 0, matched, next);
    if (matched < order.size()) {
      const size_t i = matched;
      const std::string after = i ? order[i - 1] : std::string("the start");
      return decide(false, "after " + after + ": " + order[i] + " instead of " +
                               (next < expected.size() ? plainName(expected[next]) : std::string("nothing")) + " (" +
                               withoutValues(why[i]) + ")");
    }
    if (whole) return decide(true, "");
    if (!final) return false;
    const std::string after = order.empty() ? std::string("the start") : order.back();
    return decide(false, "stuck after " + after + " (no " + plainName(expected[next]) + ")");
  }

  static bool optional(const std::string& e) { return !e.empty() && e.back() == '?'; }
  static std::string plainName(const std::string& e) { return optional(e) ? e.substr(0, e.size() - 1) : e; }
  // Whether order[i..] matches expected[j..] with every stint used and the rest of expected all
  // optional; `matched` keeps the most stints any choice matched and `next` the entry it expected.
  bool matchOrder(const std::vector<std::string>& order, size_t i, size_t j, size_t& matched, size_t& next) const {
    const std::vector<std::string>& expected = row_.order;
    if (i > matched || (i == matched && j > next)) matched = i, next = j;
    if (j == expected.size()) return i == order.size();
    if (optional(expected[j]) && matchOrder(order, i, j + 1, matched, next)) return true;
    if (i < order.size() && order[i] == plainName(expected[j])) return matchOrder(order, i + 1, j + 1, matched, next);
    return i == order.size() && std::all_of(expected.begin() + static_cast<long>(j), expected.end(), optional);
  }

  const Row& row_;
  size_t next_ = 0;
  bool activated_ = false, active_ = false, reachedO_ = false, decided_ = false, inP_ = false;
  std::string lastExclusion_;
  std::vector<TransitionLine> transitions_;
  Outcome outcome_;
};

// keepStory: the commands and transitions of a failed run; fullLog: every log entry of the run
// (--log, to replay one run with --only and read its controllers' traces).
Outcome runOne(const PreparedRow& p, const std::string& text, uint64_t seed, bool keepStory, bool fullLog) {
  SceneOptions options;
  options.overrideSeed = true;
  options.seed = seed;
  if (p.row->duration > 0) {
    options.overrideDuration = true;
    options.duration = p.row->duration;
  }
  const auto start = std::chrono::steady_clock::now();
  Judge judge(*p.row);
  Outcome out;
  try {
    auto world = loadSceneText(text, p.row->scene, p.registry, options);
    const double duration = world->settings().duration;
    StepStatus status = StepStatus::Ok;
    // In chunks of 0.1 s: a run stops as soon as its outcome is known.
    while (world->time() < duration - 1e-9 && status == StepStatus::Ok) {
      status = world->runUntil(std::min(duration, world->time() + 0.1));
      if (judge.read(*world)) break;
    }
    out = judge.finish(*world, status);
    out.simulated = world->time();
    if (fullLog || (keepStory && !out.success))
      for (const LogEntry& e : world->logEntries())
        if (fullLog || e.category == "transition" || e.category == "command")
          out.story += "      " + std::to_string(e.time) + " " + e.category + (fullLog ? " " + e.source : std::string()) + ": " + e.text + "\n";
  } catch (const std::exception& e) {
    out.success = false;
    out.error = true;
    out.reason = e.what();
  }
  out.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

// --- the report ---

struct Cell {
  const Row* row = nullptr;
  double friction = 0.0;
  int runs = 0, successes = 0, outsideP = 0;
  std::map<std::string, int> reasons;
  double simulated = 0.0, wall = 0.0;

  std::string error;  // the row's scene does not load

  std::pair<std::string, int> topReason() const {
    if (!error.empty() && runs == 0) return {"does not load: " + error.substr(0, 120), 1};
    std::pair<std::string, int> best{"", 0};
    for (const auto& [r, n] : reasons)
      if (n > best.second) best = {r, n};
    return best;
  }
};

std::string percent(const Cell& c) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.0f%% (%d/%d)", c.runs ? 100.0 * c.successes / c.runs : 0.0, c.successes, c.runs);
  if (c.outsideP) return buf + std::string(" +") + std::to_string(c.outsideP) + " outside P";
  return buf;
}

std::string factor(double simulated, double wall) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1fx", wall > 0 ? simulated / wall : 0.0);
  return buf;
}

std::string markdownEscape(std::string s) {
  for (size_t i = 0; (i = s.find('|', i)) != std::string::npos; i += 2) s.replace(i, 1, "\\|");
  return s;
}

std::vector<std::string> splitList(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  for (std::string w; std::getline(ss, w, ',');)
    if (!w.empty()) out.push_back(w);
  return out;
}

}  // namespace

int sweepCommand(const Args& args) {
  const std::vector<std::string> valued = {"--runs", "--seed", "--jobs", "--rows", "--frictions", "--markdown", "--only"};
  const Args pos = positionals(args, valued);
  if (pos.size() != 1)
    throw Error("usage: stuntman sweep SWEEP.yaml [--runs N] [--seed S] [--jobs N] [--rows a,b] [--frictions 0.4,1] "
                "[--markdown FILE] [--no-timing] [--no-speed] [--verbose] [--only K [--log]]");
  Spec spec = loadSpec(pos[0]);
  std::string value;
  int runsOverride = 0;
  if (option(args, "--runs", value)) runsOverride = std::stoi(value);
  if (option(args, "--seed", value)) spec.seed = std::stoull(value);
  int jobs = 1;
  if (option(args, "--jobs", value)) jobs = std::max(1, std::stoi(value));
  if (option(args, "--frictions", value)) {
    spec.frictions.clear();
    for (const auto& f : splitList(value)) spec.frictions.push_back(std::stod(f));
  }
  if (option(args, "--rows", value)) {
    const auto wanted = splitList(value);
    for (const auto& w : wanted)
      if (std::none_of(spec.rows.begin(), spec.rows.end(), [&](const Row& r) { return r.name == w; }))
        throw Error("--rows: no row '" + w + "' in " + spec.file);
    std::erase_if(spec.rows, [&](const Row& r) { return std::find(wanted.begin(), wanted.end(), r.name) == wanted.end(); });
  }
  // --only K: run K of each cell alone (its seed is the same as in the full sweep), to replay a
  // failure; --log prints its whole log.
  int only = -1;
  if (option(args, "--only", value)) only = std::stoi(value);
  const bool fullLog = flag(args, "--log");
  if (fullLog && only < 0) throw Error("--log needs --only K (one run per cell)");
  const bool timing = !flag(args, "--no-timing"), verbose = flag(args, "--verbose") || fullLog;

  // The real-time factor of the speed scene, unperturbed, on this thread: the fastest of three
  // runs (the least disturbed by the rest of the machine; the bench app's rule too), and their
  // median beside it.
  std::string speedLine;
  if (!spec.speedScene.empty() && timing && !flag(args, "--no-speed")) {
    std::vector<double> walls;
    double simulated = 0.0;
    bool diverged = false;
    Registry registry;  // (outlives the worlds: their objects live in its plugins)
    for (int run = 0; run < 3; ++run) {
      std::unique_ptr<World> world;
      try {
        if (run == 0) loadScenePlugins(registry, spec.speedScene);
        world = loadScene(spec.speedScene, registry);
      } catch (const std::exception& e) {
        std::fprintf(stderr, "stuntman sweep: the speed scene does not load: %s\n", e.what());
        break;
      }
      const auto start = std::chrono::steady_clock::now();
      const StepStatus status = world->runUntil(world->settings().duration);
      walls.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
      simulated = world->time();
      diverged = diverged || status != StepStatus::Ok;
    }
    if (!walls.empty()) {
      std::sort(walls.begin(), walls.end());
      const double wall = walls.front(), median = walls[walls.size() / 2];
      char buf[512];
      std::snprintf(buf, sizeof buf,
                    "speed: %s headless, one thread: %.1f s simulated in %.2f s wall = %.1fx real time (fastest of %zu "
                    "runs; median %.2f s = %.1fx)%s",
                    fs::path(spec.speedScene).filename().c_str(), simulated, wall, simulated / wall, walls.size(), median,
                    simulated / median, diverged ? " (diverged)" : "");
      speedLine = buf;
      std::printf("%s\n", speedLine.c_str());
      std::fflush(stdout);
    }
  }

  // Prepare the rows, then the cells (row x friction) and their runs as one list of tasks.
  std::vector<std::unique_ptr<PreparedRow>> prepared;
  for (const Row& r : spec.rows) {
    auto p = std::make_unique<PreparedRow>();
    p->row = &r;
    try {
      prepare(*p);
    } catch (const std::exception& e) {
      p->loadError = e.what();
      std::fprintf(stderr, "stuntman sweep: row '%s' skipped: %s\n", r.name.c_str(), e.what());
    }
    prepared.push_back(std::move(p));
  }
  std::vector<Cell> cells;
  struct Task {
    size_t row, cell;
    int run;
  };
  std::vector<Task> tasks;
  for (size_t i = 0; i < spec.rows.size(); ++i) {
    // A row's own `runs` stands (fewer for a slow row, more for one that is rarely inside its P);
    // --runs N sets the sweep's and caps every row.
    const int sweepRuns = runsOverride > 0 ? runsOverride : spec.runs;
    const int rowRuns = spec.rows[i].runs;
    const int runs = rowRuns > 0 ? (runsOverride > 0 ? std::min(rowRuns, runsOverride) : rowRuns) : sweepRuns;
    for (const double f : spec.frictions) {
      Cell cell;
      cell.row = &spec.rows[i];
      cell.friction = f;
      cell.error = prepared[i]->loadError;
      cells.push_back(std::move(cell));
      if (!prepared[i]->loadError.empty()) continue;
      for (int k = 0; k < runs; ++k)
        if (only < 0 || k == only) tasks.push_back({i, cells.size() - 1, k});
    }
  }

  // Run: each worker takes the next task; results land in their task's slot.
  std::vector<Outcome> outcomes(tasks.size());
  std::atomic<size_t> nextTask{0};
  std::mutex yamlMutex, printMutex;
  auto worker = [&] {
    for (size_t t; (t = nextTask++) < tasks.size();) {
      const Task& task = tasks[t];
      const PreparedRow& p = *prepared[task.row];
      const uint64_t seed = splitmix(splitmix(spec.seed ^ fnv(p.row->name)) + static_cast<uint64_t>(task.run));
      std::string text;
      {
        // yaml-cpp nodes share memory: clone and emit one at a time.
        const std::lock_guard<std::mutex> lock(yamlMutex);
        std::mt19937_64 rng(seed);
        text = perturbedScene(p, cells[task.cell].friction, rng);
      }
      outcomes[t] = runOne(p, text, seed, verbose, fullLog);
      if (verbose) {
        const std::lock_guard<std::mutex> lock(printMutex);
        std::printf("  %s mu=%g run %d: %s%s (%.2f s simulated)\n", p.row->name.c_str(), cells[task.cell].friction, task.run,
                    outcomes[t].success ? "ok" : outcomes[t].outsideP ? "outside P, not counted: " : "FAIL: ",
                    outcomes[t].reason.c_str(), outcomes[t].simulated);
        std::fputs(outcomes[t].story.c_str(), stdout);
        outcomes[t].story.clear();
        std::fflush(stdout);
      }
    }
  };
  std::vector<std::thread> threads;
  for (int j = 1; j < jobs; ++j) threads.emplace_back(worker);
  worker();
  for (auto& th : threads) th.join();
  for (size_t t = 0; t < tasks.size(); ++t) {
    Cell& c = cells[tasks[t].cell];
    if (outcomes[t].error) {
      // A scene or controller file that does not load (edited under a running sweep, a plugin
      // older than its YAML): reported, not counted.
      if (c.error.empty()) c.error = outcomes[t].reason;
      continue;
    }
    c.simulated += outcomes[t].simulated;
    c.wall += outcomes[t].wall;
    if (outcomes[t].outsideP) {
      ++c.outsideP;
      continue;
    }
    ++c.runs;
    if (outcomes[t].success) ++c.successes;
    else ++c.reasons[outcomes[t].reason];
    
  }

  // The table.
  std::printf("%-26s %-24s %5s  %-30s %s%s\n", "row", "controller", "mu", "success", timing ? "rtf     " : "",
              "top failure reason (count)");
  for (const Cell& c : cells) {
    const auto [reason, count] = c.topReason();
    std::printf("%-26s %-24s %5.2f  %-30s %s%s\n", c.row->name.c_str(), c.row->controller.c_str(), c.friction,
                percent(c).c_str(), timing ? (factor(c.simulated, c.wall) + std::string(8 - std::min<size_t>(8, factor(c.simulated, c.wall).size()), ' ')).c_str() : "",
                count ? (reason + " (" + std::to_string(count) + ")").c_str() : "-");
  }
  double simulated = 0, wall = 0;
  for (const Cell& c : cells) simulated += c.simulated, wall += c.wall;
  if (timing)
    std::printf("all runs: %.1f s simulated in %.1f s wall = %s real time (%d job%s)\n", simulated, wall,
                factor(simulated, wall).c_str(), jobs, jobs > 1 ? "s" : "");

  std::string markdownFile;
  if (option(args, "--markdown", markdownFile)) {
    std::ofstream md(markdownFile);
    if (!md) throw Error("--markdown: cannot write " + markdownFile);
    md << "| row | controller |";
    for (const double f : spec.frictions) md << " μ = " << f << " |";
    md << "\n|---|---|";
    for (size_t i = 0; i < spec.frictions.size(); ++i) md << "---|";
    md << "\n";
    for (size_t i = 0; i < cells.size(); i += spec.frictions.size()) {
      md << "| " << cells[i].row->name << " | " << cells[i].row->controller << " |";
      for (size_t k = 0; k < spec.frictions.size(); ++k) md << " " << percent(cells[i + k]) << " |";
      md << "\n";
    }
    md << "\n| row | μ | success | top failure reason (count) |" << (timing ? " real-time factor |" : "") << "\n";
    md << "|---|---|---|---|" << (timing ? "---|" : "") << "\n";
    for (const Cell& c : cells) {
      const auto [reason, count] = c.topReason();
      md << "| " << c.row->name << " | " << c.friction << " | " << percent(c) << " | "
         << (count ? markdownEscape(reason) + " (" + std::to_string(count) + ")" : std::string("—")) << " |";
      if (timing) md << " " << factor(c.simulated, c.wall) << " |";
      md << "\n";
    }
    if (timing) {
      md << "\nAll runs: " << factor(simulated, wall) << " real time (" << jobs << " job" << (jobs > 1 ? "s" : "") << ").";
      if (!speedLine.empty()) md << " " << speedLine << ".";
      md << "\n";
    }
  }
  return 0;
}

}  // namespace stuntman::cli
