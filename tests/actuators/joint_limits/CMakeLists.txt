# Joint limits: the exponential-spring law, and the actuator's DOF mapping on the two characters.
stuntman_add_test(NAME joint_limits_test SOURCES exponential_spring_test.cpp joint_limits_test.cpp
  LIBS stuntman_core stuntman_exponential_spring LABELS joint_limits)
add_dependencies(joint_limits_test stuntman_joint_limits)
