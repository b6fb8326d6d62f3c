// Conditions as data: the pre-conditions P, expected performance E and post-conditions O of a
// controller (§2 and §4 of The Virtual Stuntman, Faloutsos, van de Panne, Terzopoulos 2001),
// written in YAML as lists of short sentences over the shared sensor vocabulary (sensors.hpp,
// docs/sensors.md), parsed once at load into an evaluable tree, evaluated every control step
// without allocation. A list holds when every item holds; evaluation reports which item failed.
//
//   preconditions:
//     - com.speed < 0.3                          # a sensor value compared with a number
//     - com.in_support                           # a flag
//     - not contact.hip                          # not / and / or, parentheses
//     - posture(thigh, knee, waist) < 0.1        # (1/n) Σ |q_i − q0_i| over roles, joints, DOFs
//     - posture(thigh=-1.43, knee=2.92) < 0.8    # ... with targets q0
//     - -0.5 < facing.y < 0.1                    # a chained comparison
//     - facing.y > 0.97 or contact.head
//     - abs(up.z) < 0.05
//     - asymmetry(hip_l, hip_r) > 0.2            # |q_i − q_j|
//     - q(knee_l.flex) > 0.3                     # one joint angle, rad
//     - time < 4                                 # s since the controller started
//     - "phase == kneel: up.y > 0.7"             # A: B  — only while A holds must B hold
//     - com.speed < arg1                         # the goal's first argument (`dive 30` → 30)
//
// Grammar (one item; words are case-sensitive; whitespace is free):
//   item       := either [":" either]           A: B means "not A or B" (a guard)
//   either     := both {"or" both}
//   both       := unary {"and" unary}
//   unary      := "not" unary | "(" either ")" | "true" | "false" | phase | comparison | flag
//   phase      := "phase" ("==" | "!=") WORD
//   comparison := value CMP value [CMP value]   CMP: < <= > >= == !=
//   flag       := NAME                           a flag sensor, or a controller value (≠ 0)
//   value      := NUMBER | "-" NUMBER | NAME | "abs(" value ")" | "posture(" TERM {"," TERM} ")"
//               | "q(" DOF ")" | "asymmetry(" DOF "," DOF ")"
//   NAME       := a sensor of sensorCatalogue() (com.speed, up.y, contact.feet, ...),
//                 "time" (s since the controller started; 0 while bidding), "phase.time" (s since
//                 the current phase began), "arg1".."arg9" (the goal's arguments, NaN if absent),
//                 or a name the controller declares in code (ConditionVocabulary::values)
//   TERM       := ROLE|JOINT|DOF ["=" NUMBER]    as SensorConfig::parsePosture
// A NaN operand makes every comparison false. Errors name the file, line, column, key path and
// the unknown word, with a did-you-mean.
#pragma once

#include "stuntman/error.hpp"
#include "stuntman/sensors.hpp"

#include <yaml-cpp/yaml.h>

#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace stuntman {

// The words a condition may use beyond the sensor catalogue.
struct ConditionVocabulary {
  // Roles, joints and DOFs of the character, for posture(), q() and asymmetry(). Null: those
  // functions are refused.
  const SensorConfig* config = nullptr;
  // Values the controller computes in code (its hooks for what data cannot say), read from
  // ConditionInputs::custom by index. Used alone they are flags (true when ≠ 0).
  std::vector<std::string> values;
  // The controller's phase names, for checking `phase == WORD`; empty: any word.
  std::vector<std::string> phases;
};

// What one evaluation reads. Spans must outlive the call.
struct ConditionInputs {
  const Sensors* sensors = nullptr;
  double time = 0.0;              // s since the controller started (0 while bidding)
  double phaseTime = 0.0;         // s since the controller's current phase began
  std::string_view phase;         // the controller's current phase
  std::span<const double> args;   // the goal's arguments as numbers (NaN where not numeric)
  std::span<const double> custom; // ConditionVocabulary::values, by index
};

// An ordered list of conditions that holds when every item holds.
class ConditionList {
 public:
  ConditionList() = default;

  // Parses a YAML sequence of condition strings (a lone string is a list of one; a one-key mapping
  // `{A: B}` — what YAML makes of an unquoted `A: B` — is the guard "A: B"). A null node is an
  // empty list. Throws SceneError at the offending item and word.
  static ConditionList parse(const YAML::Node& node, const ConditionVocabulary& vocabulary, const std::string& file,
                             const std::string& keyPath);
  // Parses one item; `where` is the location of its first character.
  void add(std::string_view text, const ConditionVocabulary& vocabulary, const Location& where = {});

  size_t size() const { return items_.size(); }
  bool empty() const { return items_.empty(); }
  const std::string& text(size_t i) const { return items_.at(i).text; }
  const Location& where(size_t i) const { return items_.at(i).where; }

  // Index of the first item that does not hold, or -1 when all hold (an empty list holds).
  // Never allocates, never throws.
  int firstFailing(const ConditionInputs& in) const;
  bool holds(const ConditionInputs& in) const { return firstFailing(in) < 0; }
  bool holds(size_t i, const ConditionInputs& in) const;
  // Item i with the current value of every operand, for logs:
  //   "com.speed < 0.3 (com.speed = 0.52)"
  std::string explain(size_t i, const ConditionInputs& in) const;

 private:
  enum class Op : uint8_t {
    Number, Sensor, Custom, Time, PhaseTime, Arg, Posture, Abs, Angle, Asymmetry,  // values
    Less, LessEq, Greater, GreaterEq, Equal, NotEqual,                            // comparisons
    And, Or, Not, Implies, PhaseIs, PhaseIsNot, Truth, FlagOf                     // booleans
  };
  struct Node {
    Op op = Op::Number;
    int a = -1, b = -1;               // children
    int index = -1;                   // custom value, goal argument, posture spec, q coordinate
    int index2 = -1;                  // asymmetry's second coordinate
    double number = 0.0;              // Number; Truth: 1 or 0
    const SensorInfo* sensor = nullptr;
    std::string text;                 // leaf name, for explain(); PhaseIs: the phase word
  };
  struct Item {
    std::string text;
    Location where;
    int root = -1;
  };
  friend class ConditionParser;

  double value(int node, const ConditionInputs& in) const;
  bool truth(int node, const ConditionInputs& in) const;
  void leaves(int node, std::vector<int>& out) const;

  std::vector<Node> nodes_;
  std::vector<Item> items_;
  std::vector<PostureSpec> postures_;
};

}  // namespace stuntman
