# stuntman_render: the one OpenGL 3.3 renderer (window and offscreen), plus the GL-free pieces it
# is built on (meshes, camera, overlays, picking, images, a pose-only system). OpenGL and OSMesa
# are loaded at run time, so nothing here links libGL: the viewer and headless capture can share
# one process.
find_package(TinyGLTF REQUIRED)
find_path(STUNTMAN_STB_INCLUDE_DIR stb_image_write.h PATH_SUFFIXES stb REQUIRED)
find_library(STUNTMAN_STB_LIBRARY stb REQUIRED)
find_path(STUNTMAN_GL_INCLUDE_DIR GL/glcorearb.h REQUIRED)

add_library(stuntman_render STATIC
  src/camera.cpp src/gl_api.cpp src/gltf_mesh.cpp src/image.cpp src/mesh.cpp src/offscreen_context.cpp
  src/overlays.cpp src/picking.cpp src/pose_system.cpp src/renderer.cpp)
target_include_directories(stuntman_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_include_directories(stuntman_render SYSTEM PRIVATE ${STUNTMAN_STB_INCLUDE_DIR} ${STUNTMAN_GL_INCLUDE_DIR})
target_link_libraries(stuntman_render PUBLIC stuntman_core PRIVATE TinyGLTF::TinyGLTF ${STUNTMAN_STB_LIBRARY}
  ${CMAKE_DL_LIBS})
stuntman_target_warnings(stuntman_render)
