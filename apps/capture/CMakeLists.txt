# stuntman_capture: headless capture of a run (PNG frames and ffmpeg video under OSMesa) and motion
# export (glTF 2.0 binary, BVH, CSV), for `stuntman run`. Every file is written under a temporary
# name and renamed into place.
find_package(TinyGLTF REQUIRED)
add_library(stuntman_capture STATIC
  src/atomic_file.cpp src/bvh_export.cpp src/csv_export.cpp src/gltf_export.cpp src/motion_clip.cpp
  src/run_recorder.cpp src/video_encoder.cpp)
target_include_directories(stuntman_capture PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_include_directories(stuntman_capture SYSTEM PRIVATE ${STUNTMAN_STB_INCLUDE_DIR})
target_link_libraries(stuntman_capture PUBLIC stuntman_render PRIVATE TinyGLTF::TinyGLTF)
stuntman_target_warnings(stuntman_capture)
