#include "stuntman/world.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace stuntman {

World::World(WorldSettings settings) : settings_(std::move(settings)), rng_(settings_.seed) {
  registerCoreCommands();
}

World::~World() {
  if (initialized_) {
    // Shut down in reverse order of init; destruction then follows member order.
    for (auto it = actuators_.rbegin(); it != actuators_.rend(); ++it) (*it)->shutdown(*this);
    for (auto it = simulators_.rbegin(); it != simulators_.rend(); ++it) (*it)->shutdown(*this);
    for (auto it = geometries_.rbegin(); it != geometries_.rend(); ++it) (*it)->shutdown(*this);
    for (auto it = systems_.rbegin(); it != systems_.rend(); ++it) (*it)->shutdown(*this);
  }
  // Objects hold pointers to each other: actuators first, systems last.
  actuators_.clear();
  simulators_.clear();
  geometries_.clear();
  systems_.clear();
}

System& World::add(Instance<System> s) { return *systems_.emplace_back(std::move(s)); }
Simulator& World::add(Instance<Simulator> s) { return *simulators_.emplace_back(std::move(s)); }
Actuator& World::add(Instance<Actuator> a) { return *actuators_.emplace_back(std::move(a)); }
Geometry& World::add(Instance<Geometry> g) { return *geometries_.emplace_back(std::move(g)); }

namespace {
template <class T>
Instance<T> downcast(Instance<Object> o) {
  InstanceDeleter d = o.get_deleter();
  return Instance<T>(static_cast<T*>(o.release()), d);
}
}  // namespace

Object& World::create(const Registry& registry, Kind kind, const std::string& type, const std::string& name,
                      const Params& params) {
  Instance<Object> o;
  Object* raw = nullptr;
  try {
    o = registry.create(kind, type);
    o->setIdentity(name, type);
    o->setParams(params);
    raw = o.get();
    raw->configure(params);
  } catch (...) {
    rethrowOwned(params.where(""), std::string(kindName(kind)) + " '" + name + "' (" + type + "): ");
  }
  switch (kind) {
    case Kind::System: add(downcast<System>(std::move(o))); break;
    case Kind::Simulator: add(downcast<Simulator>(std::move(o))); break;
    case Kind::Actuator: add(downcast<Actuator>(std::move(o))); break;
    case Kind::Geometry: add(downcast<Geometry>(std::move(o))); break;
  }
  return *raw;
}

Object* World::find(const std::string& name) const {
  for (const auto& s : systems_)
    if (s->name() == name) return s.get();
  for (const auto& s : simulators_)
    if (s->name() == name) return s.get();
  for (const auto& s : actuators_)
    if (s->name() == name) return s.get();
  for (const auto& s : geometries_)
    if (s->name() == name) return s.get();
  return nullptr;
}

System* World::findSystem(const std::string& name) const {
  for (const auto& s : systems_)
    if (s->name() == name) return s.get();
  return nullptr;
}

void World::init() {
  if (settings_.timestep <= 0) throw Error("world: timestep must be positive");
  controlEvery_ = std::max<uint64_t>(1, static_cast<uint64_t>(std::llround(settings_.controlStep / settings_.timestep)));
  auto initAll = [&](auto& list) {
    for (auto& o : list) {
      try {
        o->init(*this);
      } catch (...) {
        rethrowOwned(Location{}, std::string(kindName(o->kind())) + " '" + o->name() + "' (" + o->typeName() +
                                     ") failed to initialise: ");
      }
    }
  };
  initAll(systems_);
  initAll(geometries_);
  initAll(simulators_);
  initAll(actuators_);
  std::stable_sort(timeline_.begin(), timeline_.end(),
                   [](const TimelineEvent& a, const TimelineEvent& b) { return a.time < b.time; });
  initialized_ = true;
  for (auto& s : simulators_) s->refreshBodies();
}

void World::schedule(TimelineEvent event) {
  // Check now, so that a scene with a bad command fails at load, not minutes into a run.
  commands_.parse(event.command);
  auto it = std::upper_bound(timeline_.begin() + static_cast<long>(nextEvent_), timeline_.end(), event.time,
                             [](double t, const TimelineEvent& e) { return t < e.time; });
  timeline_.insert(it, std::move(event));
}

void World::runDueTimeline() {
  while (nextEvent_ < timeline_.size() && timeline_[nextEvent_].time <= time_ + 0.5 * settings_.timestep) {
    const TimelineEvent& e = timeline_[nextEvent_++];
    try {
      execute(e.command);
    } catch (const Error& err) {
      log("error", "timeline", e.where.str() + ": " + err.what());
    }
  }
}

StepStatus World::step() {
  runDueTimeline();
  if (stepCount_ % controlEvery_ == 0)
    for (auto& a : actuators_) a->control(*this);
  StepStatus status = StepStatus::Ok;
  for (auto& s : simulators_)
    if (s->step(*this, time_, settings_.timestep) != StepStatus::Ok) status = StepStatus::Diverged;
  ++stepCount_;
  time_ = static_cast<double>(stepCount_) * settings_.timestep;
  contacts_.clear();
  for (auto& a : actuators_) a->afterStep(*this);
  if (status != StepStatus::Ok) {
    for (auto& s : systems_)
      if (s->diverged && !s->divergence.what.empty() && s->divergence.time >= time_ - 2 * settings_.timestep)
        log("error", s->name(), "diverged at t=" + std::to_string(s->divergence.time) + " s, body '" +
                                    s->divergence.body + "': " + s->divergence.what + " (last finite state kept)");
  }
  return status;
}

StepStatus World::runUntil(double until, const std::function<void(double)>& progress) {
  StepStatus status = StepStatus::Ok;
  while (time_ < until - 0.5 * settings_.timestep) {
    if (step() != StepStatus::Ok) status = StepStatus::Diverged;
    if (progress && stepCount_ % controlEvery_ == 0) progress(time_);
  }
  return status;
}

void World::exert(Stage& stage) {
  for (auto& a : actuators_) {
    bool acts = a->systems.empty();
    for (System* s : a->systems)
      if (stage.find(s)) acts = true;
    if (acts) a->exert(*this, stage);
  }
}

void World::execute(const std::string& line) {
  const Command cmd = commands_.parse(line);
  const CommandSpec* spec = commands_.find(cmd.verb);
  log("command", spec->owner.empty() ? "console" : spec->owner, line);
  spec->run(*this, cmd);
}

void World::log(std::string category, std::string source, std::string text) {
  log_.push_back(LogEntry{time_, std::move(category), std::move(source), std::move(text)});
  if (onLog) onLog(log_.back());
}

WorldSnapshot World::snapshot() const {
  WorldSnapshot s;
  s.time = time_;
  s.stepCount = stepCount_;
  for (const auto& sys : systems_) {
    s.q.push_back(sys->q);
    s.v.push_back(sys->v);
  }
  return s;
}

void World::restore(const WorldSnapshot& s) {
  if (s.q.size() != systems_.size()) throw Error("snapshot does not match this world's systems");
  time_ = s.time;
  stepCount_ = s.stepCount;
  for (size_t i = 0; i < systems_.size(); ++i) {
    systems_[i]->q = s.q[i];
    systems_[i]->v = s.v[i];
  }
  nextEvent_ = 0;
  while (nextEvent_ < timeline_.size() && timeline_[nextEvent_].time < time_ - 0.5 * settings_.timestep) ++nextEvent_;
  for (auto& sim : simulators_) sim->refreshBodies();
}

uint64_t hashDoubles(const double* values, size_t count, uint64_t h) {
  for (size_t i = 0; i < count; ++i) {
    double x = values[i] == 0.0 ? 0.0 : values[i];
    unsigned char bytes[sizeof(double)];
    std::memcpy(bytes, &x, sizeof(double));
    for (unsigned char b : bytes) {
      h ^= b;
      h *= 1099511628211ull;
    }
  }
  return h;
}

uint64_t World::stateHash() const {
  uint64_t h = 1469598103934665603ull;
  for (const auto& s : systems_) {
    h = hashDoubles(s->q.data(), static_cast<size_t>(s->q.size()), h);
    h = hashDoubles(s->v.data(), static_cast<size_t>(s->v.size()), h);
  }
  return h;
}

void World::registerCoreCommands() {
  commands_.add({"help", {{"verb", ArgType::Word, true}}, "list the commands, or describe one", "",
                 [](World& w, const Command& c) {
                   if (c.has(0)) {
                     const CommandSpec* s = w.commands().find(c.word(0));
                     if (!s) throw CommandError("no command '" + c.word(0) + "'" + didYouMean(c.word(0), w.commands().verbs()));
                     w.log("help", "console", s->usage() + "  " + s->help);
                   } else {
                     w.log("help", "console", "commands:\n" + w.commands().helpText());
                   }
                 }});
  commands_.add({"pause", {}, "pause the simulation (interactive front ends)", "",
                 [](World& w, const Command&) { w.paused = true; }});
  commands_.add({"play", {}, "resume the simulation", "", [](World& w, const Command&) { w.paused = false; }});
  commands_.add({"set", {{"target", ArgType::Word}, {"value", ArgType::Rest}},
                 "set OBJECT.PARAM to a value, checked against its declaration (e.g. set ground.friction 0.6)", "",
                 [](World& w, const Command& c) {
                   const std::string& target = c.word(0);
                   const size_t dot = target.find('.');
                   if (dot == std::string::npos) throw CommandError("'set' wants OBJECT.PARAM, found '" + target + "'");
                   const std::string objName = target.substr(0, dot), param = target.substr(dot + 1);
                   Object* o = w.find(objName);
                   if (!o) throw CommandError("no object named '" + objName + "'");
                   if (!c.has(1)) throw CommandError("'set " + target + "' needs a value");
                   std::string text;
                   for (size_t i = 1; i < c.args.size(); ++i) text += (i > 1 ? " " : "") + c.args[i];
                   Params p = o->params();
                   try {
                     p.set(param, YAML::Load(text));
                   } catch (const Error& e) {
                     throw CommandError("set " + target + ": " + e.message());
                   }
                   o->configure(p);  // configure first: if it refuses, nothing changes
                   o->setParams(std::move(p));
                 }});
}

}  // namespace stuntman
