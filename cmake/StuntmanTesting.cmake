# One Catch2 main, compiled once and shared by every test executable.
if(NOT TARGET stuntman_catch_main)
  add_library(stuntman_catch_main STATIC ${CMAKE_CURRENT_LIST_DIR}/catch_main.cpp)
  target_link_libraries(stuntman_catch_main PUBLIC Catch2::Catch2)
endif()

# stuntman_add_test(NAME name SOURCES a.cpp b.cpp LIBS lib1 lib2 [LABELS l] [ENVIRONMENT VAR=value ...])
function(stuntman_add_test)
  cmake_parse_arguments(T "" "NAME" "SOURCES;LIBS;LABELS;ENVIRONMENT" ${ARGN})
  add_executable(${T_NAME} ${T_SOURCES})
  target_link_libraries(${T_NAME} PRIVATE stuntman_catch_main ${T_LIBS})
  stuntman_target_warnings(${T_NAME})
  target_compile_definitions(${T_NAME} PRIVATE
    STUNTMAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    STUNTMAN_BINARY_DIR="${PROJECT_BINARY_DIR}"
    STUNTMAN_PLUGIN_BUILD_DIR="${STUNTMAN_PLUGIN_BUILD_DIR}")
  # Catch's discovery writes PROPERTIES unquoted: each value must be a single word (one label, one
  # VAR=value), or the pairs shift.
  set(_properties LABELS "${T_LABELS}")
  if(T_ENVIRONMENT)
    list(APPEND _properties ENVIRONMENT "${T_ENVIRONMENT}")
  endif()
  catch_discover_tests(${T_NAME} TEST_PREFIX "${T_NAME}:" DISCOVERY_TIMEOUT 60 PROPERTIES ${_properties})
endfunction()
