// The one error hierarchy of load time: scenes, models, plugins, commands.
//
// Every error carries where it happened (file, line, column, key path) and says what was expected
// and what was found. The step loop never throws: it reports through status values instead.
#pragma once

#include <stdexcept>
#include <string>

namespace stuntman {

// Where in an input file something went wrong. Lines and columns are 1-based; 0 = unknown.
struct Location {
  std::string file;
  int line = 0;
  int column = 0;
  std::string keyPath;  // e.g. "actuators[2].friction"

  // "scene.yaml:12:5 (actuators[2].friction)", or whatever parts are known.
  std::string str() const;
};

class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message) : std::runtime_error(message), message_(message) {}
  Error(Location where, const std::string& message)
      : std::runtime_error(where.str() + ": " + message), where_(std::move(where)), message_(message) {}

  const Location& where() const { return where_; }
  // The message without the location prefix.
  const std::string& message() const { return message_; }

 private:
  Location where_;
  std::string message_;
};

class SceneError : public Error { using Error::Error; };
class ModelError : public Error { using Error::Error; };
class PluginError : public Error { using Error::Error; };
class CommandError : public Error { using Error::Error; };

// Inside a catch block around a call into a plugin: rethrows the exception being handled as a
// copy made by the core — a core error as its own type (a plugin's own subclass of Error sliced
// to Error), anything else as Error(where, prefix + what()). An exception object built in a
// plugin points at the plugin's copy of its class's vtable (the error classes are header-only,
// plugins are built with hidden symbols); a scene that fails to load unloads its plugins as it
// unwinds, and such an object reaching main would crash the process at e.what().
[[noreturn]] void rethrowOwned(const Location& where, const std::string& prefix);

}  // namespace stuntman
