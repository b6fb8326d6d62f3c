# Scenario tests of the robot's controllers, one folder per skill, and of the robot sequence.
stuntman_add_subdirectories()
