// The stuntman-geometry plugin: static shapes of the environment, queried by exact signed distance.
#include "geometry_types.hpp"

#include "stuntman/plugin.hpp"

using namespace stuntman::geometry;

STUNTMAN_PLUGIN("stuntman-geometry", "1.0.0", planeType(), boxType(), stairsType(), slopeType())
