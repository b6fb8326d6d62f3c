// The `pose` controller: a pose controller that is all data (§4, Fig. 5) — its states, targets,
// gains and transitions come from the `poses` and `states` of its interface file
// (pose_controller.hpp), like its P, E and O.
#include "stuntman/plugin.hpp"
#include "stuntman/pose_controller.hpp"

STUNTMAN_PLUGIN("stuntman-controller-pose", "0.1.0",
                STUNTMAN_TYPE_NOPARAMS(Actuator, "pose", stuntman::PoseController,
                                       "a finite-state machine of poses read from its interface file"))
