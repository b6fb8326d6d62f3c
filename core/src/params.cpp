#include "stuntman/params.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

namespace stuntman {

namespace {

Location locationOf(const YAML::Node& node, const std::string& file, const std::string& keyPath) {
  Location where{file, 0, 0, keyPath};
  if (node.IsDefined()) {
    const YAML::Mark mark = node.Mark();
    if (mark.line >= 0) {
      where.line = mark.line + 1;
      where.column = mark.column + 1;
    }
  }
  return where;
}

std::string describeNode(const YAML::Node& node) {
  if (!node.IsDefined() || node.IsNull()) return "nothing";
  if (node.IsScalar()) return "'" + node.Scalar() + "'";
  if (node.IsSequence()) return "a list of " + std::to_string(node.size());
  return "a mapping";
}

bool isNumber(const YAML::Node& node, double* out) {
  if (!node.IsScalar()) return false;
  try {
    *out = node.as<double>();
    return std::isfinite(*out) || node.Scalar() == ".inf" || node.Scalar() == "-.inf";
  } catch (const YAML::Exception&) {
    return false;
  }
}

bool isInteger(const YAML::Node& node, long* out) {
  if (!node.IsScalar()) return false;
  try {
    *out = node.as<long>();
    return true;
  } catch (const YAML::Exception&) {
    return false;
  }
}

bool isBool(const YAML::Node& node, bool* out) {
  if (!node.IsScalar()) return false;
  try {
    *out = node.as<bool>();
    return true;
  } catch (const YAML::Exception&) {
    return false;
  }
}

size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t sub = prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, sub});
    }
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

}  // namespace

const char* paramTypeName(uint32_t type) {
  switch (type) {
    case STUNTMAN_PARAM_DOUBLE: return "number";
    case STUNTMAN_PARAM_INT: return "integer";
    case STUNTMAN_PARAM_BOOL: return "boolean";
    case STUNTMAN_PARAM_STRING: return "string";
    case STUNTMAN_PARAM_VEC3: return "vector [x, y, z]";
    case STUNTMAN_PARAM_DOUBLE_LIST: return "list of numbers";
    case STUNTMAN_PARAM_STRING_LIST: return "list of names";
    case STUNTMAN_PARAM_PATH: return "file path";
    case STUNTMAN_PARAM_NODE: return "YAML value";
  }
  return "unknown type";
}

std::string closestMatch(const std::string& word, std::span<const std::string> candidates) {
  std::string best;
  size_t bestDistance = static_cast<size_t>(-1);
  for (const auto& c : candidates) {
    const size_t d = editDistance(word, c);
    if (d < bestDistance) {
      bestDistance = d;
      best = c;
    }
  }
  // Suggest only what is plausibly a typo: at most a third of the word wrong (and at least 1).
  const size_t allowed = std::max<size_t>(2, word.size() / 3);
  return bestDistance <= allowed ? best : std::string();
}

std::string didYouMean(const std::string& word, std::span<const std::string> candidates) {
  const std::string best = closestMatch(word, candidates);
  return best.empty() ? std::string() : ", did you mean '" + best + "'?";
}

void checkParamValue(const ParamDecl& decl, const YAML::Node& value, const Location& where) {
  const std::string expected = std::string("expected a ") + paramTypeName(decl.type);
  auto fail = [&](const std::string& what) {
    throw SceneError(where, "parameter '" + std::string(decl.name) + "': " + what);
  };
  auto checkRange = [&](double x) {
    if (decl.minValue <= decl.maxValue && (x < decl.minValue || x > decl.maxValue)) {
      std::ostringstream os;
      os << "expected a value in [" << decl.minValue << ", " << decl.maxValue << "]"
         << (decl.units && *decl.units ? std::string(" ") + decl.units : std::string())
         << ", found " << x;
      fail(os.str());
    }
  };
  double x = 0;
  long n = 0;
  bool b = false;
  switch (decl.type) {
    case STUNTMAN_PARAM_DOUBLE:
      if (!isNumber(value, &x)) fail(expected + ", found " + describeNode(value));
      checkRange(x);
      break;
    case STUNTMAN_PARAM_INT:
      if (!isInteger(value, &n)) fail(expected + ", found " + describeNode(value));
      checkRange(static_cast<double>(n));
      break;
    case STUNTMAN_PARAM_BOOL:
      if (!isBool(value, &b)) fail(expected + " (true or false), found " + describeNode(value));
      break;
    case STUNTMAN_PARAM_STRING:
    case STUNTMAN_PARAM_PATH:
      if (!value.IsScalar()) fail(expected + ", found " + describeNode(value));
      break;
    case STUNTMAN_PARAM_VEC3:
      if (!value.IsSequence() || value.size() != 3) fail(expected + ", found " + describeNode(value));
      for (const auto& e : value)
        if (!isNumber(e, &x)) fail(expected + ", found a non-number " + describeNode(e));
      break;
    case STUNTMAN_PARAM_DOUBLE_LIST:
      if (!value.IsSequence()) fail(expected + ", found " + describeNode(value));
      for (const auto& e : value) {
        if (!isNumber(e, &x)) fail(expected + ", found a non-number " + describeNode(e));
        checkRange(x);
      }
      break;
    case STUNTMAN_PARAM_STRING_LIST:
      if (!value.IsSequence()) fail(expected + ", found " + describeNode(value));
      for (const auto& e : value)
        if (!e.IsScalar()) fail(expected + ", found " + describeNode(e));
      break;
    case STUNTMAN_PARAM_NODE:
      break;
    default:
      fail("declared with an unknown type " + std::to_string(decl.type));
  }
}

Params Params::check(const YAML::Node& node, std::span<const ParamDecl> decls, const std::string& file,
                     const std::string& keyPath, std::span<const std::string> reserved) {
  Params p;
  p.decls_ = decls;
  p.file_ = file;
  p.keyPath_ = keyPath;
  p.baseDir_ = file.empty() ? std::string() : std::filesystem::path(file).parent_path().string();
  p.self_ = locationOf(node, file, keyPath);
  if (node.IsDefined() && !node.IsNull() && !node.IsMap())
    throw SceneError(p.self_, "expected a mapping of parameters, found " + describeNode(node));

  std::vector<std::string> known;
  for (const auto& d : decls) known.emplace_back(d.name);
  for (const auto& r : reserved) known.push_back(r);

  if (node.IsMap()) {
    for (const auto& kv : node) {
      const std::string key = kv.first.as<std::string>();
      if (std::find(reserved.begin(), reserved.end(), key) != reserved.end()) continue;
      const std::string path = keyPath.empty() ? key : keyPath + "." + key;
      const Location where = locationOf(kv.first, file, path);
      const ParamDecl* d = nullptr;
      for (const auto& decl : decls)
        if (key == decl.name) d = &decl;
      if (!d) {
        std::string msg = "unknown key '" + key + "'" + didYouMean(key, known);
        if (known.empty()) {
          msg += "; this takes no parameters";
        } else if (didYouMean(key, known).empty()) {
          msg += "; known keys:";
          for (const auto& k : known) msg += " " + k;
        }
        throw SceneError(where, msg);
      }
      checkParamValue(*d, kv.second, locationOf(kv.second, file, path));
      p.values_[key] = Value{kv.second, locationOf(kv.second, file, path)};
    }
  }
  for (const auto& d : decls) {
    if (p.values_.count(d.name)) continue;
    if (!d.defaultValue) {
      throw SceneError(p.self_, std::string("missing required parameter '") + d.name + "' (" +
                                    paramTypeName(d.type) + (d.help ? std::string(": ") + d.help : "") + ")");
    }
    YAML::Node def = YAML::Load(d.defaultValue);
    p.values_[d.name] = Value{def, p.self_};
  }
  return p;
}

const ParamDecl* Params::decl(const std::string& name) const {
  for (const auto& d : decls_)
    if (name == d.name) return &d;
  return nullptr;
}

void Params::set(const std::string& name, const YAML::Node& value) {
  const ParamDecl* d = decl(name);
  if (!d) {
    std::vector<std::string> known;
    for (const auto& x : decls_) known.emplace_back(x.name);
    throw SceneError(Location{file_, 0, 0, keyPath_}, "no parameter '" + name + "'" + didYouMean(name, known));
  }
  Location where{"<command>", 0, 0, keyPath_ + "." + name};
  checkParamValue(*d, value, where);
  values_[name] = Value{value, where};
}

YAML::Node Params::node(const std::string& name) const {
  auto it = values_.find(name);
  if (it == values_.end()) throw Error(self_, "no parameter '" + name + "' was declared");
  return it->second.node;
}

Location Params::where(const std::string& name) const {
  auto it = values_.find(name);
  return it == values_.end() ? self_ : it->second.where;
}

double Params::getDouble(const std::string& name) const { return node(name).as<double>(); }
int Params::getInt(const std::string& name) const { return node(name).as<int>(); }
bool Params::getBool(const std::string& name) const { return node(name).as<bool>(); }
std::string Params::getString(const std::string& name) const {
  const YAML::Node n = node(name);
  return n.IsNull() ? std::string() : n.as<std::string>();
}
std::string Params::getPath(const std::string& name) const {
  const std::string s = getString(name);
  if (s.empty()) return s;
  std::filesystem::path p(s);
  if (p.is_absolute() || baseDir_.empty()) return s;
  return (std::filesystem::path(baseDir_) / p).lexically_normal().string();
}
Vec3 Params::getVec3(const std::string& name) const {
  const YAML::Node n = node(name);
  return Vec3(n[0].as<double>(), n[1].as<double>(), n[2].as<double>());
}
std::vector<double> Params::getDoubles(const std::string& name) const {
  std::vector<double> out;
  for (const auto& e : node(name)) out.push_back(e.as<double>());
  return out;
}
std::vector<std::string> Params::getStrings(const std::string& name) const {
  std::vector<std::string> out;
  for (const auto& e : node(name)) out.push_back(e.as<std::string>());
  return out;
}

}  // namespace stuntman
