# The skeleton's controllers, one folder per skill (a folder joins once it has a CMakeLists.txt);
# their interface files are in assets/controllers/skeleton/. All of them use the biped toolkit.
file(GLOB _skeleton_skills LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir IN LISTS _skeleton_skills)
  if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${dir} AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
