#include "stuntman/scene.hpp"

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

namespace fs = std::filesystem;

namespace stuntman {

namespace {

const ParamDecl kWorldParams[] = {
    {"timestep", STUNTMAN_PARAM_DOUBLE, "0.0005", "s", 1e-6, 0.1, "integrator time step"},
    {"control_step", STUNTMAN_PARAM_DOUBLE, "0.005", "s", 1e-6, 1.0, "how often controllers decide"},
    {"duration", STUNTMAN_PARAM_DOUBLE, "10", "s", 0.0, 1e6, "how long `stuntman run` simulates"},
    {"gravity", STUNTMAN_PARAM_VEC3, "[0, -9.81, 0]", "m/s^2", 1, 0, "gravitational acceleration (y up)"},
    {"seed", STUNTMAN_PARAM_INT, "1", "", 0, 2147483647, "seed of every random number in the scene"},
};

const std::vector<std::string> kTopKeys = {"world", "plugin_path", "systems", "geometries", "simulators", "actuators",
                                           "timeline"};

Location at(const YAML::Node& n, const std::string& file, const std::string& path) {
  Location where{file, 0, 0, path};
  if (n.IsDefined() && n.Mark().line >= 0) {
    where.line = n.Mark().line + 1;
    where.column = n.Mark().column + 1;
  }
  return where;
}

std::string joinNames(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
  return s.empty() ? "(none)" : s;
}

std::string unknownTypeMessage(const Registry& registry, Kind kind, const std::string& type) {
  std::vector<std::string> known;
  for (const auto* t : registry.types(kind)) known.push_back(t->name);
  std::string msg = std::string("unknown ") + kindName(kind) + " type '" + type + "'" + didYouMean(type, known) +
                    "\n  known " + kindName(kind) + " types: " + joinNames(known) +
                    "\n  plugin folders searched: " + joinNames(registry.searchedFolders());
  for (const auto& r : registry.refusals()) msg += "\n  refused: " + r.path + ": " + r.reason;
  return msg;
}

std::vector<std::string> scenePluginFolders(const std::string& sceneFile, const YAML::Node& root) {
  std::vector<std::string> folders;
  const fs::path dir = fs::path(sceneFile).parent_path();
  if (root.IsMap() && root["plugin_path"]) {
    const YAML::Node pp = root["plugin_path"];
    if (!pp.IsSequence())
      throw SceneError(at(pp, sceneFile, "plugin_path"), "expected a list of folders, found a " +
                                                            std::string(pp.IsMap() ? "mapping" : "single value"));
    for (const auto& e : pp) {
      const fs::path p = e.as<std::string>();
      folders.push_back((p.is_absolute() ? p : dir / p).lexically_normal().string());
    }
  }
  folders.push_back((dir / "plugins").string());
  return folders;
}

YAML::Node parseYaml(const std::string& text, const std::string& fileName) {
  try {
    return YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw SceneError(Location{fileName, e.mark.line + 1, e.mark.column + 1, ""}, "YAML syntax error: " + e.msg);
  }
}

std::string readFile(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw SceneError(Location{path, 0, 0, ""}, "cannot open the scene file");
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

}  // namespace

void loadScenePlugins(Registry& registry, const std::string& sceneFile) {
  const YAML::Node root = parseYaml(readFile(sceneFile), sceneFile);
  std::vector<std::string> folders = scenePluginFolders(sceneFile, root);
  for (auto& f : defaultPluginFolders()) folders.push_back(f);
  registry.loadFolders(folders);
}

std::unique_ptr<World> loadScene(const std::string& sceneFile, const Registry& registry, const SceneOptions& options) {
  return loadSceneText(readFile(sceneFile), sceneFile, registry, options);
}

std::unique_ptr<World> loadSceneText(const std::string& text, const std::string& file, const Registry& registry,
                                     const SceneOptions& options) {
  const YAML::Node root = parseYaml(text, file);
  if (!root.IsMap()) throw SceneError(at(root, file, ""), "expected a scene (a mapping with 'world', 'systems', ...)");
  for (const auto& kv : root) {
    const std::string key = kv.first.as<std::string>();
    if (std::find(kTopKeys.begin(), kTopKeys.end(), key) == kTopKeys.end()) {
      std::string hint = didYouMean(key, kTopKeys);
      throw SceneError(at(kv.first, file, key),
                       "unknown key '" + key + "'" + (hint.empty() ? "; expected one of: " + joinNames(kTopKeys) : hint));
    }
  }

  const Params w = Params::check(root["world"], kWorldParams, file, "world");
  WorldSettings settings;
  settings.timestep = w.getDouble("timestep");
  settings.controlStep = w.getDouble("control_step");
  settings.duration = options.overrideDuration ? options.duration : w.getDouble("duration");
  settings.gravity = w.getVec3("gravity");
  settings.seed = options.overrideSeed ? options.seed : static_cast<uint64_t>(w.getInt("seed"));
  if (settings.controlStep < settings.timestep)
    throw SceneError(w.where("control_step"), "control_step must be at least the timestep (" +
                                                  std::to_string(settings.timestep) + " s)");
  auto world = std::make_unique<World>(settings);
  world->sceneFile = file;
  world->sceneDir = fs::path(file).parent_path().string();

  std::set<std::string> names;
  const Kind order[] = {Kind::System, Kind::Geometry, Kind::Simulator, Kind::Actuator};
  for (Kind kind : order) {
    const std::string section = kindPluralKey(kind);
    const YAML::Node list = root[section];
    if (!list) continue;
    if (!list.IsSequence())
      throw SceneError(at(list, file, section), "expected a list of " + section + " (each '- name: ...  type: ...')");
    for (size_t i = 0; i < list.size(); ++i) {
      const YAML::Node entry = list[i];
      const std::string path = section + "[" + std::to_string(i) + "]";
      if (!entry.IsMap()) throw SceneError(at(entry, file, path), "expected a mapping with 'name' and 'type'");
      if (!entry["type"])
        throw SceneError(at(entry, file, path), std::string("missing 'type': which ") + kindName(kind) + " type is this?");
      const std::string type = entry["type"].as<std::string>();
      const std::string name = entry["name"] ? entry["name"].as<std::string>() : type;
      if (!names.insert(name).second)
        throw SceneError(at(entry["name"] ? entry["name"] : entry, file, path + ".name"),
                         "the name '" + name + "' is used twice; every object needs its own name");
      const TypeEntry* t = registry.find(kind, type);
      if (!t) throw SceneError(at(entry["type"], file, path + ".type"), unknownTypeMessage(registry, kind, type));

      std::vector<std::string> reserved = {"name", "type"};
      const bool hasTargets = kind == Kind::Simulator || kind == Kind::Actuator;
      if (hasTargets) reserved.push_back("systems");
      const Params params = Params::check(entry, t->params, file, path, reserved);

      std::vector<System*> targets;
      if (hasTargets && entry["systems"]) {
        const YAML::Node sys = entry["systems"];
        if (!sys.IsSequence()) throw SceneError(at(sys, file, path + ".systems"), "expected a list of system names");
        std::vector<std::string> known;
        for (const auto& s : world->systems()) known.push_back(s->name());
        for (size_t j = 0; j < sys.size(); ++j) {
          const std::string sname = sys[j].as<std::string>();
          System* s = world->findSystem(sname);
          if (!s)
            throw SceneError(at(sys[j], file, path + ".systems[" + std::to_string(j) + "]"),
                             "no system named '" + sname + "'" + didYouMean(sname, known) + "; systems: " + joinNames(known));
          targets.push_back(s);
        }
      }
      Object* o = nullptr;
      try {
        o = &world->create(registry, kind, type, name, params);
      } catch (const PluginError& e) {
        throw PluginError(at(entry, file, path), e.what());
      } catch (const SceneError&) {
        throw;
      } catch (const Error& e) {
        if (!e.where().file.empty()) throw;
        throw SceneError(at(entry, file, path), e.what());
      }
      if (auto* sim = dynamic_cast<Simulator*>(o)) sim->systems = targets;
      if (auto* act = dynamic_cast<Actuator*>(o)) act->systems = targets;
    }
  }
  // Every system with dynamics must be integrated by exactly one simulator.
  for (const auto& s : world->systems()) {
    if (!s->model()) continue;
    int owners = 0;
    for (const auto& sim : world->simulators())
      for (System* t : sim->systems) owners += t == s.get();
    if (owners > 1)
      throw SceneError(Location{file, 0, 0, "simulators"}, "system '" + s->name() + "' is integrated by " +
                                                               std::to_string(owners) + " simulators; one at most");
  }

  try {
    world->init();
  } catch (const Error& e) {
    if (!e.where().file.empty()) throw;
    throw SceneError(Location{file, 0, 0, ""}, e.what());
  }

  if (const YAML::Node tl = root["timeline"]) {
    if (!tl.IsSequence()) throw SceneError(at(tl, file, "timeline"), "expected a list of {at: SECONDS, do: COMMAND}");
    for (size_t i = 0; i < tl.size(); ++i) {
      const std::string path = "timeline[" + std::to_string(i) + "]";
      static const ParamDecl kEventParams[] = {
          {"at", STUNTMAN_PARAM_DOUBLE, nullptr, "s", 0.0, 1e9, "when to run the command"},
          {"do", STUNTMAN_PARAM_STRING, nullptr, "", 1, 0, "the command, as typed in the console"},
      };
      const Params ev = Params::check(tl[i], kEventParams, file, path);
      TimelineEvent event{ev.getDouble("at"), ev.getString("do"), ev.where("do")};
      try {
        world->schedule(event);
      } catch (const CommandError& e) {
        throw SceneError(event.where, e.what());
      }
    }
  }
  return world;
}

}  // namespace stuntman
