# --- cli tests (lead) ---
add_subdirectory(stuntman)

# --- renderer, capture and viewer tests ---
# The renderer under OSMesa (golden image), export formats, headless capture, and the viewer driven
# under Xvfb. Built with STUNTMAN_BUILD_VIEWER only.
if(TARGET stuntman_render)
  stuntman_add_test(NAME apps_render_test SOURCES render_test.cpp LIBS stuntman_render LABELS apps)
  find_package(TinyGLTF REQUIRED)
  stuntman_add_test(NAME apps_export_test SOURCES export_test.cpp LIBS stuntman_capture TinyGLTF::TinyGLTF
    LABELS apps)
  target_include_directories(apps_export_test SYSTEM PRIVATE ${STUNTMAN_STB_INCLUDE_DIR})
  stuntman_add_test(NAME apps_viewer_test SOURCES viewer_test.cpp LIBS stuntman_viewer LABELS apps)
  # The viewer in a real window: needs xvfb-run (package xvfb) and the stuntman-view executable.
  stuntman_add_test(NAME apps_viewer_xvfb_test SOURCES viewer_xvfb_test.cpp LIBS stuntman_render LABELS "apps;xvfb")
  target_compile_definitions(apps_viewer_xvfb_test PRIVATE STUNTMAN_VIEWER_EXE="$<TARGET_FILE:stuntman-view>")
  add_dependencies(apps_viewer_xvfb_test stuntman-view)
endif()
