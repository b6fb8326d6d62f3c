// Finding, checking and loading plugin libraries, and the registry of types by (kind, name).
//
// The loader searches an ordered path — the scene's own plugin folders, STUNTMAN_PLUGIN_PATH,
// the build tree, the install prefix — and opens every `*.so` it finds there. A library is
// refused, with a message naming the file and the cause, when it is not a shared library, has an
// unresolved dependency (with dlerror's text), has no entry symbol, was built for another API
// version or with other struct sizes, or provides a type whose (kind, name) is already taken.
// Refusals are kept, not fatal: only a scene that needs a missing type fails, and its message lists
// the known types of that kind, the paths searched and the refused libraries.
#pragma once

#include "stuntman/error.hpp"
#include "stuntman/object.hpp"
#include "stuntman/plugin_abi.h"

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace stuntman {

// An open plugin library; closed when the last instance and registry entry using it are gone.
class Library {
 public:
  Library(void* handle, std::string path, const StuntmanPluginInfo* info);
  ~Library();
  Library(const Library&) = delete;
  Library& operator=(const Library&) = delete;
  const std::string& path() const { return path_; }
  const StuntmanPluginInfo& info() const { return *info_; }

 private:
  void* handle_;
  std::string path_;
  const StuntmanPluginInfo* info_;
};

// Destroys an instance with its library's own destroy, then lets go of the library.
struct InstanceDeleter {
  std::shared_ptr<Library> library;
  StuntmanDestroyFn destroy = nullptr;
  void operator()(Object* object) const;
};
template <class T>
using Instance = std::unique_ptr<T, InstanceDeleter>;

struct TypeEntry {
  Kind kind;
  std::string name, summary;
  std::span<const ParamDecl> params;
  StuntmanCreateFn create = nullptr;
  StuntmanDestroyFn destroy = nullptr;
  std::shared_ptr<Library> library;  // null for a type built into the executable
  std::string origin;                // the library's path, or "built-in"
};

struct Refusal {
  std::string path, reason;
};

class Registry {
 public:
  // Registers one type; throws PluginError if (kind, name) is taken.
  void add(TypeEntry entry);
  const TypeEntry* find(Kind kind, const std::string& name) const;
  std::vector<const TypeEntry*> types(Kind kind) const;
  std::vector<const TypeEntry*> all() const;

  // Opens one library and registers its types; returns false and records a Refusal if refused.
  bool loadLibrary(const std::string& path);
  // Loads every `*.so` in each folder, in path order, files sorted by name.
  void loadFolders(const std::vector<std::string>& folders);

  const std::vector<Refusal>& refusals() const { return refusals_; }
  const std::vector<std::string>& searchedFolders() const { return searched_; }
  const std::vector<std::shared_ptr<Library>>& libraries() const { return libraries_; }

  // Creates an instance of a registered type; throws PluginError if create fails or throws.
  Instance<Object> create(Kind kind, const std::string& name) const;

 private:
  std::map<std::pair<Kind, std::string>, TypeEntry> types_;
  std::vector<Refusal> refusals_;
  std::vector<std::string> searched_;
  std::vector<std::shared_ptr<Library>> libraries_;
};

// The default search path, without the scene's folders: STUNTMAN_PLUGIN_PATH (colon-separated),
// then the build tree's plugin folders, then the install prefix's, each only if it exists.
std::vector<std::string> defaultPluginFolders();

// Checks a plugin's entry data against this core's ABI; returns "" or the reason for refusal.
std::string checkPluginInfo(const StuntmanPluginInfo* info);

}  // namespace stuntman
