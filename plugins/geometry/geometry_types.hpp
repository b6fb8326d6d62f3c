// The terrain and prop geometries of the stuntman-geometry plugin, one type per file; the plugin
// entry (geometry_plugin.cpp) lists these type records.
#pragma once

#include "stuntman/plugin_abi.h"

namespace stuntman::geometry {

StuntmanTypeInfo planeType();   // plane.cpp: an infinite plane (the ground)
StuntmanTypeInfo boxType();     // box.cpp: an oriented box (a seat, a platform, a wall)
StuntmanTypeInfo stairsType();  // stairs.cpp: a solid flight of steps
StuntmanTypeInfo slopeType();   // slope.cpp: an inclined plane or a finite ramp

}  // namespace stuntman::geometry
