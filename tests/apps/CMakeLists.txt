# --- cli tests (lead) ---
add_subdirectory(stuntman)

# --- renderer, capture and viewer tests ---
# The renderer under OSMesa (golden image), export formats, headless capture, and the viewer driven
# under Xvfb. Built with STUNTMAN_BUILD_VIEWER only.
if(TARGET stuntman_render)
  # Under the sanitizers, Mesa (llvmpipe, OSMesa, the GL loader) leaks from driver modules it has
  # already unloaded — LeakSanitizer sees them as "<unknown module>", so no suppression can name
  # them. Leak detection is off for the GL tests only; every other ASan and UBSan check stays on.
  set(gl_env "")
  if(STUNTMAN_SANITIZE)
    set(gl_env "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")
  endif()
  stuntman_add_test(NAME apps_render_test SOURCES render_test.cpp LIBS stuntman_render LABELS apps
    ENVIRONMENT ${gl_env})
  find_package(TinyGLTF REQUIRED)
  stuntman_add_test(NAME apps_export_test SOURCES export_test.cpp LIBS stuntman_capture TinyGLTF::TinyGLTF
    LABELS apps ENVIRONMENT ${gl_env})
  target_include_directories(apps_export_test SYSTEM PRIVATE ${STUNTMAN_STB_INCLUDE_DIR})
  stuntman_add_test(NAME apps_viewer_test SOURCES viewer_test.cpp LIBS stuntman_viewer LABELS apps
    ENVIRONMENT ${gl_env})
  # The viewer in a real window: needs xvfb-run (package xvfb) and the stuntman-view executable.
  stuntman_add_test(NAME apps_viewer_xvfb_test SOURCES viewer_xvfb_test.cpp LIBS stuntman_render LABELS apps
    ENVIRONMENT ${gl_env})
  target_compile_definitions(apps_viewer_xvfb_test PRIVATE STUNTMAN_VIEWER_EXE="$<TARGET_FILE:stuntman-view>")
  add_dependencies(apps_viewer_xvfb_test stuntman-view)
endif()
