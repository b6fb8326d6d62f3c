# stuntman_viewer: the GLFW + Dear ImGui viewer on the shared renderer (`stuntman view`), and the
# stuntman-view executable that runs it alone. Console, playback and mouse push are GL-free.
find_package(glfw3 3.3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)

add_library(stuntman_viewer STATIC src/console.cpp src/mouse_push.cpp src/playback.cpp src/viewer_window.cpp)
target_include_directories(stuntman_viewer PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(stuntman_viewer PUBLIC stuntman_render PRIVATE stuntman_capture glfw PkgConfig::IMGUI
  ${CMAKE_DL_LIBS})
stuntman_target_warnings(stuntman_viewer)

add_executable(stuntman-view main.cpp)
target_link_libraries(stuntman-view PRIVATE stuntman_viewer)
stuntman_target_warnings(stuntman-view)
