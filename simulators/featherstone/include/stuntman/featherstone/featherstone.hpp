// The whole public API of stuntman_featherstone, for convenience.
#pragma once

#include "stuntman/featherstone/aba.hpp"
#include "stuntman/featherstone/build_model.hpp"
#include "stuntman/featherstone/configuration.hpp"
#include "stuntman/featherstone/crba.hpp"
#include "stuntman/featherstone/external_forces.hpp"
#include "stuntman/featherstone/integrators.hpp"
#include "stuntman/featherstone/kinematics.hpp"
#include "stuntman/featherstone/model.hpp"
#include "stuntman/featherstone/planar_aba.hpp"
#include "stuntman/featherstone/planar_dynamics.hpp"
#include "stuntman/featherstone/rnea.hpp"
#include "stuntman/featherstone/spatial.hpp"
#include "stuntman/featherstone/spatial_dynamics.hpp"
#include "stuntman/featherstone/state.hpp"
#include "stuntman/featherstone/test_trees.hpp"
#include "stuntman/featherstone/whole_body.hpp"
