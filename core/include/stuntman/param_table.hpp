// Parameters declared once (STYLE.md: "one definition per parameter, Box2D Def-style"): a table
// of entries, each naming a parameter, the field of a settings struct it fills, its default, units,
// range and help. The table gives the type's ParamDecl array for STUNTMAN_TYPE, reads checked
// Params into the struct, and gives the struct of defaults — so a default is written in one place
// and no member initialiser can repeat or contradict it.
//
//   struct FallSettings { double reach; bool tuck; };
//   constexpr auto kFall = stuntman::makeParamTable<FallSettings>({
//       {"reach", &FallSettings::reach, "1.6", "rad", 0.0, 3.1, "shoulder flexion"},
//       {"tuck", &FallSettings::tuck, "true", "chin to the chest"},
//   });
//   STUNTMAN_TYPE(Actuator, "fall", Fall, kFall.decls, "...")
//   void configure(const Params& p) override { s_ = kFall.read(p); }
//
// Booleans are booleans (STUNTMAN_PARAM_BOOL); lists of names are string lists; a free-form YAML
// value (a pose given as a mapping, STUNTMAN_PARAM_NODE) is kept as a YAML::Node, its shape
// checked by the type's own code.
//
// A stage shared by several controllers keeps its settings in a struct without defaults; each
// controller's settings derive from it and its table names the stage's fields under the
// controller's own names, defaults and ranges (`{"close_over", &Settings::over, ...}`).
#pragma once

#include "stuntman/params.hpp"

#include <cstddef>
#include <string>
#include <vector>

namespace stuntman {

namespace detail {
// Out of line: inlined into a table's read() for settings without a YAML::Node field, the
// assignment through a null member pointer (never taken) trips GCC's -Warray-bounds.
[[gnu::noinline]] inline void assignNode(YAML::Node& to, const YAML::Node& from) { to = from; }
}  // namespace detail

template <class S>
struct ParamEntry {
  const char* name = nullptr;
  double S::*number = nullptr;
  int S::*integer = nullptr;
  bool S::*flag = nullptr;
  std::string S::*text = nullptr;
  std::vector<std::string> S::*names = nullptr;
  std::vector<double> S::*numbers = nullptr;
  YAML::Node S::*node = nullptr;
  const char* defaultValue = nullptr;  // YAML text
  const char* units = "";
  double minValue = 1.0, maxValue = 0.0;  // min > max: unbounded (lists: no count bound)
  const char* help = "";

  constexpr ParamEntry() = default;
  // A number in [lo, hi].
  constexpr ParamEntry(const char* n, double S::*f, const char* def, const char* u, double lo, double hi, const char* h)
      : name(n), number(f), defaultValue(def), units(u), minValue(lo), maxValue(hi), help(h) {}
  constexpr ParamEntry(const char* n, int S::*f, const char* def, const char* u, double lo, double hi, const char* h)
      : name(n), integer(f), defaultValue(def), units(u), minValue(lo), maxValue(hi), help(h) {}
  // A boolean ("true" / "false").
  constexpr ParamEntry(const char* n, bool S::*f, const char* def, const char* h)
      : name(n), flag(f), defaultValue(def), help(h) {}
  // A word (a joint's name).
  constexpr ParamEntry(const char* n, std::string S::*f, const char* def, const char* h)
      : name(n), text(f), defaultValue(def), help(h) {}
  // A list of names (DOFs, joints, roles) or of numbers.
  constexpr ParamEntry(const char* n, std::vector<std::string> S::*f, const char* def, const char* h)
      : name(n), names(f), defaultValue(def), help(h) {}
  constexpr ParamEntry(const char* n, std::vector<double> S::*f, const char* def, const char* u, const char* h)
      : name(n), numbers(f), defaultValue(def), units(u), help(h) {}
  // A YAML value of any shape (a mapping of DOF names to angles).
  constexpr ParamEntry(const char* n, YAML::Node S::*f, const char* def, const char* u, const char* h)
      : name(n), node(f), defaultValue(def), units(u), help(h) {}

  constexpr ParamDecl decl() const {
    const uint32_t type = number    ? STUNTMAN_PARAM_DOUBLE
                          : integer ? STUNTMAN_PARAM_INT
                          : flag    ? STUNTMAN_PARAM_BOOL
                          : text    ? STUNTMAN_PARAM_STRING
                          : names   ? STUNTMAN_PARAM_STRING_LIST
                          : node    ? STUNTMAN_PARAM_NODE
                                    : STUNTMAN_PARAM_DOUBLE_LIST;
    return ParamDecl{name, type, defaultValue, units, minValue, maxValue, help};
  }

  void read(const Params& p, S& s) const {
    if (number) s.*number = p.getDouble(name);
    if (integer) s.*integer = p.getInt(name);
    if (flag) s.*flag = p.getBool(name);
    if (text) s.*text = p.getString(name);
    if (names) s.*names = p.getStrings(name);
    if (numbers) s.*numbers = p.getDoubles(name);
    if (node) detail::assignNode(s.*node, p.node(name));
  }
};

template <class S, size_t N>
struct ParamTable {
  ParamEntry<S> entries[N];
  ParamDecl decls[N];  // for STUNTMAN_TYPE

  // Every field from checked parameters (Params::check filled in the defaults).
  S read(const Params& p) const {
    S s{};
    for (const ParamEntry<S>& e : entries) e.read(p, s);
    return s;
  }
  // The struct of the declared defaults.
  S defaults() const { return read(Params::check(YAML::Node(YAML::NodeType::Map), decls, "<defaults>", "params")); }
  static constexpr size_t size() { return N; }
};

template <class S, size_t N>
constexpr ParamTable<S, N> makeParamTable(const ParamEntry<S> (&entries)[N]) {
  ParamTable<S, N> t{};
  for (size_t i = 0; i < N; ++i) {
    t.entries[i] = entries[i];
    t.decls[i] = entries[i].decl();
  }
  return t;
}

// Two tables' entries as one (a controller's own parameters after a shared stage's).
template <class S, size_t N, size_t M>
constexpr ParamTable<S, N + M> joinParamTables(const ParamTable<S, N>& a, const ParamTable<S, M>& b) {
  ParamTable<S, N + M> t{};
  for (size_t i = 0; i < N; ++i) t.entries[i] = a.entries[i], t.decls[i] = a.decls[i];
  for (size_t i = 0; i < M; ++i) t.entries[N + i] = b.entries[i], t.decls[N + i] = b.decls[i];
  return t;
}

}  // namespace stuntman
