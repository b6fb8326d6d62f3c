# The biped toolkit: geometry from the model, heading frame and support, limb IK, ankle torques
# within the sole. A static library linked into the controller plugins of both characters.
add_library(stuntman_biped STATIC
  src/body_model.cpp src/joint_angles.cpp src/limb_ik.cpp src/heading_frame.cpp src/foot_torque.cpp)
target_include_directories(stuntman_biped PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(stuntman_biped PUBLIC stuntman_core)
set_target_properties(stuntman_biped PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
stuntman_target_warnings(stuntman_biped)
