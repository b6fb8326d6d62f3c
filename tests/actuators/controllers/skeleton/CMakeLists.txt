# Scenario tests of the skeleton's controllers, one folder per skill.
stuntman_add_subdirectories()
