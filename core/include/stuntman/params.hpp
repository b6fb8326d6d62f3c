// Declared parameters and their checked values.
//
// A type declares its parameters (name, type, default, units, range, help) in its plugin entry.
// The scene loader checks each instance's YAML mapping against the declaration — unknown keys,
// wrong types, out-of-range numbers — before the object sees anything, then hands the object a
// Params with every declared parameter present (defaults filled in).
#pragma once

#include "stuntman/error.hpp"
#include "stuntman/model_description.hpp"
#include "stuntman/plugin_abi.h"

#include <yaml-cpp/yaml.h>

#include <map>
#include <span>
#include <string>
#include <vector>

namespace stuntman {

using ParamDecl = StuntmanParamDecl;
const char* paramTypeName(uint32_t type);

class Params {
 public:
  Params() = default;

  // Checks `node` (a mapping) against `decls`, ignoring the keys in `reserved`. Throws SceneError
  // naming file, line, key path, what was expected and what was found.
  static Params check(const YAML::Node& node, std::span<const ParamDecl> decls, const std::string& file,
                      const std::string& keyPath, std::span<const std::string> reserved = {});

  bool has(const std::string& name) const { return values_.count(name) != 0; }
  double getDouble(const std::string& name) const;
  int getInt(const std::string& name) const;
  bool getBool(const std::string& name) const;
  std::string getString(const std::string& name) const;
  // A PATH parameter, resolved against the scene's folder.
  std::string getPath(const std::string& name) const;
  Vec3 getVec3(const std::string& name) const;
  std::vector<double> getDoubles(const std::string& name) const;
  std::vector<std::string> getStrings(const std::string& name) const;
  YAML::Node node(const std::string& name) const;
  // Where a value was written (or the instance itself, for a default), for the type's own errors.
  Location where(const std::string& name) const;
  const std::string& file() const { return file_; }
  const std::string& keyPath() const { return keyPath_; }

  // Replaces one value after checking it against its declaration (the `set` command).
  void set(const std::string& name, const YAML::Node& value);
  std::span<const ParamDecl> decls() const { return decls_; }

 private:
  const ParamDecl* decl(const std::string& name) const;
  struct Value {
    YAML::Node node;
    Location where;
  };
  std::map<std::string, Value> values_;
  std::span<const ParamDecl> decls_;
  std::string file_, keyPath_, baseDir_;
  Location self_;
};

// Checks one value against one declaration; throws SceneError at `where` if it does not fit.
void checkParamValue(const ParamDecl& decl, const YAML::Node& value, const Location& where);

// The closest candidate by edit distance, or "" when none is close enough to suggest.
std::string closestMatch(const std::string& word, std::span<const std::string> candidates);
// ", did you mean 'x'?" or "".
std::string didYouMean(const std::string& word, std::span<const std::string> candidates);

}  // namespace stuntman
