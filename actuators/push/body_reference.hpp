// Naming a body on the command line: `system.body`, or just `body` when exactly one of the
// candidate systems has a body of that name. Used by the push and throw verbs.
#pragma once

#include "stuntman/object.hpp"

#include <string>
#include <vector>

namespace stuntman {

struct BodyReference {
  System* system = nullptr;
  int body = -1;  // index in system->model()->bodies
};

// Resolves `text` among `candidates` (systems without a model are ignored). Throws CommandError
// saying what was not found, or which systems make a bare body name ambiguous.
BodyReference resolveBody(const std::string& text, const std::vector<System*>& candidates);

// Position of the body's centre of mass (world) at the committed state.
Vec3 bodyCom(const BodyReference& ref);

}  // namespace stuntman
