#include "stuntman/error.hpp"

#include <exception>
#include <typeinfo>

namespace stuntman {

std::string Location::str() const {
  // append() rather than `a + b`: GCC 12 warns falsely (-Wrestrict) on some string concatenations.
  std::string s = file.empty() ? std::string("<input>") : file;
  if (line > 0) {
    s.append(":").append(std::to_string(line));
    if (column > 0) s.append(":").append(std::to_string(column));
  }
  if (!keyPath.empty()) s.append(" (").append(keyPath).append(")");
  return s;
}

void rethrowOwned(const Location& where, const std::string& prefix) {
  const bool known = !where.file.empty() || where.line > 0 || !where.keyPath.empty();
  try {
    throw;
  } catch (const Error& e) {
    // Copies made here, by core code: their vtables are the core's whatever the thrower was.
    const std::type_info& t = typeid(e);
    if (t == typeid(SceneError)) throw SceneError(static_cast<const SceneError&>(e));
    if (t == typeid(ModelError)) throw ModelError(static_cast<const ModelError&>(e));
    if (t == typeid(PluginError)) throw PluginError(static_cast<const PluginError&>(e));
    if (t == typeid(CommandError)) throw CommandError(static_cast<const CommandError&>(e));
    throw Error(e);  // a plugin's own subclass, sliced
  } catch (const std::exception& e) {
    if (known) throw Error(where, prefix + e.what());
    throw Error(prefix + e.what());
  } catch (...) {
    if (known) throw Error(where, prefix + "an exception that is not a std::exception");
    throw Error(prefix + "an exception that is not a std::exception");
  }
}

}  // namespace stuntman
