// Per-state parameters of pose controllers with feedback in code (the robot's prone_to_kneel and
// supine_to_kneel, the skeleton's prone_to_crouch): a parameter `x_states` names states of the
// controller's pose machine, and lists `x_...` give one value per named state. These resolve the
// names to the machine's state ids and find a state's place in such a list.
#pragma once

#include "stuntman/pose_controller.hpp"

#include <algorithm>
#include <string>
#include <vector>

namespace stuntman::biped {

// The ids of the states `names` of `machine`; throws naming the controller `who` and the
// controller file `file` for a name the file has no state of.
inline std::vector<int> stateIds(const PoseMachine& machine, const std::vector<std::string>& names, const std::string& who,
                                 const std::string& file) {
  std::vector<int> ids;
  for (const std::string& n : names) {
    const int s = machine.find(n);
    if (s < 0) throw Error(who + ": no state '" + n + "' in " + file);
    ids.push_back(s);
  }
  return ids;
}

inline bool hasState(const std::vector<int>& states, int s) { return std::find(states.begin(), states.end(), s) != states.end(); }

// The position of state `s` in `states` (the index into a parameter list given per state), or -1.
inline int stateIndex(const std::vector<int>& states, int s) {
  const auto at = std::find(states.begin(), states.end(), s);
  return at == states.end() ? -1 : static_cast<int>(at - states.begin());
}

}  // namespace stuntman::biped
