# Deliberately broken plugins: each must be refused by the loader with its own clear reason.
# They land in the build tree's plugins/broken folder, which the loader searches after plugins/.
set(broken_dir ${STUNTMAN_PLUGIN_BUILD_DIR}/broken)
foreach(name api_version no_entry_symbol create_throws create_null struct_size duplicate_type unresolved_dependency)
  stuntman_add_plugin(broken_${name} SOURCES ${name}.cpp OUTPUT_DIR ${broken_dir} NO_INSTALL)
endforeach()
# A file named like a plugin that is not a shared library at all.
add_custom_command(OUTPUT ${broken_dir}/libbroken_not_a_library.so
  COMMAND ${CMAKE_COMMAND} -E make_directory ${broken_dir}
  COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/not_a_library.txt ${broken_dir}/libbroken_not_a_library.so
  DEPENDS not_a_library.txt)
add_custom_target(broken_not_a_library ALL DEPENDS ${broken_dir}/libbroken_not_a_library.so)
