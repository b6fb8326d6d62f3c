# Controllers: one plugin library per motor skill (stuntman::Controller, controller.hpp), created by
# the supervisor by type name. Their interface files (P, E, O, bids, poses) are in
# assets/controllers/.
stuntman_add_plugin(stuntman_controller_default SOURCES default/default_controller.cpp)
stuntman_add_plugin(stuntman_controller_balance SOURCES balance/balance_controller.cpp)
stuntman_add_plugin(stuntman_controller_pose SOURCES pose/pose_controller_plugin.cpp)
# Laid out by character, as assets/controllers/<character>/: the controllers both characters use
# here, one folder per skill (and the biped toolkit, biped/); robot/<skill>/ and skeleton/<skill>/
# hold each character's own. A folder joins once it has a CMakeLists.txt.
stuntman_add_subdirectories()
