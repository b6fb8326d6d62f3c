# The biped toolkit on both characters' models: geometry from the model, joint angles, limb IK
# against forward kinematics, the heading frame and support, ankle torques within the sole, the
# min-jerk blend; the sagittal plane (sagittal_biped.hpp) on the robot.
stuntman_add_test(NAME biped_toolkit_test
  SOURCES body_model_test.cpp joint_angles_test.cpp limb_ik_test.cpp heading_frame_test.cpp foot_torque_test.cpp min_jerk_test.cpp
          sagittal_biped_test.cpp
  LIBS stuntman_biped LABELS controllers)
