#include "stuntman/object.hpp"

namespace stuntman {

const char* kindName(Kind kind) {
  switch (kind) {
    case Kind::System: return "system";
    case Kind::Simulator: return "simulator";
    case Kind::Actuator: return "actuator";
    case Kind::Geometry: return "geometry";
  }
  return "unknown";
}

const char* kindPluralKey(Kind kind) {
  switch (kind) {
    case Kind::System: return "systems";
    case Kind::Simulator: return "simulators";
    case Kind::Actuator: return "actuators";
    case Kind::Geometry: return "geometries";
  }
  return "unknown";
}

}  // namespace stuntman
