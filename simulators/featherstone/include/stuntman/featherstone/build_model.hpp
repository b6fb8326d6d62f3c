// Building the dynamics Model from the neutral ModelDescription (core/model_description.hpp).
#pragma once

#include "stuntman/featherstone/model.hpp"
#include "stuntman/model_description.hpp"

namespace stuntman::fs {

// Checks the description and builds the Model. Throws stuntman::ModelError, naming the model,
// the joint or body, what was expected and what was found, when: bodies and joints differ in
// number; a parent is unknown or comes after its child; a body name repeats; a mass is not
// positive or an inertia is not symmetric positive semi-definite; an axis is zero or not finite;
// Rot2 axes are parallel or Rot3 axes are dependent at zero angles; a joint lists a number of
// DOF descriptions other than its DOF count (an empty list gets generated names).
Model buildModel(const ModelDescription& description);

}  // namespace stuntman::fs
