#include "stuntman/plugin_loader.hpp"
#include "stuntman/world.hpp"

#include <dlfcn.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;

namespace stuntman {

Library::Library(void* handle, std::string path, const StuntmanPluginInfo* info)
    : handle_(handle), path_(std::move(path)), info_(info) {}

Library::~Library() {
  if (handle_) dlclose(handle_);
}

void InstanceDeleter::operator()(Object* object) const {
  if (!object) return;
  if (destroy) destroy(static_cast<void*>(object));
  else delete object;
}

std::string checkPluginInfo(const StuntmanPluginInfo* info) {
  if (!info) return "its entry function returned no plugin information";
  if (info->apiVersion != STUNTMAN_PLUGIN_API_VERSION)
    return "built for plugin API version " + std::to_string(info->apiVersion) + ", this Stuntman has version " +
           std::to_string(STUNTMAN_PLUGIN_API_VERSION) + "; rebuild the plugin against this SDK";
  struct Size {
    const char* what;
    uint32_t plugin;
    size_t ours;
  };
  const Size sizes[] = {
      {"StuntmanPluginInfo", info->sizeofPluginInfo, sizeof(StuntmanPluginInfo)},
      {"StuntmanTypeInfo", info->sizeofTypeInfo, sizeof(StuntmanTypeInfo)},
      {"StuntmanParamDecl", info->sizeofParamDecl, sizeof(StuntmanParamDecl)},
      {"stuntman::System", info->sizeofSystem, sizeof(System)},
      {"stuntman::Simulator", info->sizeofSimulator, sizeof(Simulator)},
      {"stuntman::Actuator", info->sizeofActuator, sizeof(Actuator)},
      {"stuntman::Geometry", info->sizeofGeometry, sizeof(Geometry)},
      {"stuntman::World", info->sizeofWorld, sizeof(World)},
  };
  for (const auto& s : sizes)
    if (s.plugin != s.ours)
      return std::string("struct size mismatch: ") + s.what + " is " + std::to_string(s.plugin) +
             " bytes in the plugin and " + std::to_string(s.ours) +
             " bytes in this Stuntman; the plugin was built against other headers";
  if (!info->pluginName || !*info->pluginName) return "the plugin has no name";
  if (info->typeCount > 0 && !info->types) return "the plugin declares types but gives no table";
  for (uint32_t i = 0; i < info->typeCount; ++i) {
    const StuntmanTypeInfo& t = info->types[i];
    if (!t.name || !*t.name) return "type " + std::to_string(i) + " has no name";
    if (t.kind < STUNTMAN_KIND_SYSTEM || t.kind > STUNTMAN_KIND_GEOMETRY)
      return std::string("type '") + t.name + "' has an unknown kind " + std::to_string(t.kind);
    if (!t.create || !t.destroy) return std::string("type '") + t.name + "' has no create or destroy function";
    if (t.paramCount > 0 && !t.params) return std::string("type '") + t.name + "' declares parameters but gives no table";
  }
  return {};
}

void Registry::add(TypeEntry entry) {
  const auto key = std::make_pair(entry.kind, entry.name);
  auto it = types_.find(key);
  if (it != types_.end())
    throw PluginError("duplicate type name: " + std::string(kindName(entry.kind)) + " '" + entry.name +
                      "' is provided by both " + it->second.origin + " and " + entry.origin);
  types_.emplace(key, std::move(entry));
}

const TypeEntry* Registry::find(Kind kind, const std::string& name) const {
  auto it = types_.find(std::make_pair(kind, name));
  return it == types_.end() ? nullptr : &it->second;
}

std::vector<const TypeEntry*> Registry::types(Kind kind) const {
  std::vector<const TypeEntry*> out;
  for (const auto& kv : types_)
    if (kv.first.first == kind) out.push_back(&kv.second);
  return out;
}

std::vector<const TypeEntry*> Registry::all() const {
  std::vector<const TypeEntry*> out;
  for (const auto& kv : types_) out.push_back(&kv.second);
  return out;
}

namespace {

bool hasElfHeader(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  char magic[4] = {};
  f.read(magic, 4);
  return f.gcount() == 4 && magic[0] == 0x7f && magic[1] == 'E' && magic[2] == 'L' && magic[3] == 'F';
}

}  // namespace

bool Registry::loadLibrary(const std::string& path) {
  auto refuse = [&](const std::string& reason) {
    refusals_.push_back({path, reason});
    return false;
  };
  for (const auto& lib : libraries_)
    if (fs::equivalent(lib->path(), path)) return true;  // already loaded: a second path to it
  if (!hasElfHeader(path)) return refuse("not a shared library (no ELF header)");
  dlerror();
  void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) {
    const char* err = dlerror();
    const std::string text = err ? err : "unknown error";
    if (text.find("undefined symbol") != std::string::npos || text.find("cannot open shared object") != std::string::npos)
      return refuse("unresolved dependency: " + text);
    return refuse("cannot be opened: " + text);
  }
  dlerror();
  void* sym = dlsym(handle, STUNTMAN_PLUGIN_ENTRY_NAME);
  if (!sym) {
    dlclose(handle);
    return refuse(std::string("no entry symbol '") + STUNTMAN_PLUGIN_ENTRY_NAME +
                  "' (is it a Stuntman plugin? plugins end with STUNTMAN_PLUGIN(...))");
  }
  const StuntmanPluginInfo* info = nullptr;
  try {
    info = reinterpret_cast<StuntmanEntryFn>(sym)();
  } catch (...) {
    dlclose(handle);
    return refuse("its entry function threw an exception");
  }
  const std::string why = checkPluginInfo(info);
  if (!why.empty()) {
    dlclose(handle);
    return refuse(why);
  }
  auto library = std::make_shared<Library>(handle, path, info);
  // All or nothing: a library with one taken type name registers none of its types.
  for (uint32_t i = 0; i < info->typeCount; ++i) {
    const StuntmanTypeInfo& t = info->types[i];
    const Kind kind = static_cast<Kind>(t.kind);
    if (const TypeEntry* other = find(kind, t.name))
      return refuse(std::string("duplicate type name: ") + kindName(kind) + " '" + t.name + "' is already provided by " +
                    other->origin);
  }
  for (uint32_t i = 0; i < info->typeCount; ++i) {
    const StuntmanTypeInfo& t = info->types[i];
    add(TypeEntry{static_cast<Kind>(t.kind), t.name, t.summary ? t.summary : "",
                  std::span<const ParamDecl>(t.params, t.paramCount), t.create, t.destroy, library, path});
  }
  libraries_.push_back(library);
  return true;
}

void Registry::loadFolders(const std::vector<std::string>& folders) {
  for (const auto& folder : folders) {
    std::error_code ec;
    if (!fs::is_directory(folder, ec)) continue;
    const std::string canonical = fs::weakly_canonical(folder, ec).string();
    if (std::find(searched_.begin(), searched_.end(), canonical) != searched_.end()) continue;
    searched_.push_back(canonical);
    std::vector<std::string> files;
    for (const auto& e : fs::directory_iterator(folder, ec))
      if (e.is_regular_file() && e.path().extension() == ".so") files.push_back(e.path().string());
    std::sort(files.begin(), files.end());
    for (const auto& f : files) loadLibrary(f);
  }
}

Instance<Object> Registry::create(Kind kind, const std::string& name) const {
  const TypeEntry* t = find(kind, name);
  if (!t) throw PluginError(std::string("no ") + kindName(kind) + " type '" + name + "'");
  char error[1024] = {};
  void* p = t->create(error, sizeof(error));
  if (!p) {
    throw PluginError(t->origin + ": creating " + kindName(kind) + " '" + name + "' failed: " +
                      (error[0] ? std::string(error) : std::string("create returned null")));
  }
  Object* object = static_cast<Object*>(p);
  Instance<Object> instance(object, InstanceDeleter{t->library, t->destroy});
  if (object->kind() != kind)
    throw PluginError(t->origin + ": type '" + name + "' was declared a " + kindName(kind) + " but created a " +
                      kindName(object->kind()));
  return instance;
}

std::vector<std::string> defaultPluginFolders() {
  std::vector<std::string> folders;
  if (const char* env = std::getenv("STUNTMAN_PLUGIN_PATH")) {
    std::string s = env;
    size_t start = 0;
    while (start <= s.size()) {
      const size_t end = s.find(':', start);
      const std::string part = s.substr(start, end == std::string::npos ? std::string::npos : end - start);
      if (!part.empty()) folders.push_back(part);
      if (end == std::string::npos) break;
      start = end + 1;
    }
  }
  // The build tree (plugins, then the deliberately broken ones), then the install prefix.
  folders.push_back(STUNTMAN_PLUGIN_BUILD_DIR);
  folders.push_back(std::string(STUNTMAN_PLUGIN_BUILD_DIR) + "/broken");
  folders.push_back(STUNTMAN_PLUGIN_INSTALL_DIR);
  // Beside this core library wherever it was installed to (a relocated prefix).
  Dl_info self{};
  if (dladdr(reinterpret_cast<void*>(&defaultPluginFolders), &self) && self.dli_fname) {
    const fs::path here = fs::path(self.dli_fname).parent_path() / "stuntman" / "plugins";
    if (here.string() != STUNTMAN_PLUGIN_INSTALL_DIR) folders.push_back(here.string());
  }
  return folders;
}

}  // namespace stuntman
