// The OpenGL 3.3 core entry points the renderer uses, as a table of function pointers loaded
// from the current context's getProcAddress (glfwGetProcAddress for a window, OSMesaGetProcAddress
// offscreen). Nothing links libGL or libOSMesa at build time: one process may hold a GLX window and
// an OSMesa context at once, and each renderer calls the functions of its own context.
#pragma once

#include <GL/glcorearb.h>

namespace stuntman::render {

// X(return type, name without the gl prefix, parameter list)
#define STUNTMAN_GL_FUNCTIONS(X)                                                                           \
  X(PFNGLVIEWPORTPROC, Viewport) X(PFNGLCLEARCOLORPROC, ClearColor) X(PFNGLCLEARPROC, Clear)               \
  X(PFNGLENABLEPROC, Enable) X(PFNGLDISABLEPROC, Disable) X(PFNGLDEPTHFUNCPROC, DepthFunc)                 \
  X(PFNGLDEPTHMASKPROC, DepthMask) X(PFNGLCULLFACEPROC, CullFace) X(PFNGLBLENDFUNCPROC, BlendFunc)         \
  X(PFNGLPOLYGONOFFSETPROC, PolygonOffset) X(PFNGLGETERRORPROC, GetError) X(PFNGLGETSTRINGPROC, GetString) \
  X(PFNGLGETINTEGERVPROC, GetIntegerv) X(PFNGLREADPIXELSPROC, ReadPixels)                                  \
  X(PFNGLPIXELSTOREIPROC, PixelStorei) X(PFNGLFINISHPROC, Finish) X(PFNGLDRAWBUFFERPROC, DrawBuffer)       \
  X(PFNGLREADBUFFERPROC, ReadBuffer) X(PFNGLGENVERTEXARRAYSPROC, GenVertexArrays)                          \
  X(PFNGLBINDVERTEXARRAYPROC, BindVertexArray) X(PFNGLDELETEVERTEXARRAYSPROC, DeleteVertexArrays)          \
  X(PFNGLGENBUFFERSPROC, GenBuffers) X(PFNGLBINDBUFFERPROC, BindBuffer) X(PFNGLBUFFERDATAPROC, BufferData) \
  X(PFNGLDELETEBUFFERSPROC, DeleteBuffers) X(PFNGLVERTEXATTRIBPOINTERPROC, VertexAttribPointer)            \
  X(PFNGLENABLEVERTEXATTRIBARRAYPROC, EnableVertexAttribArray) X(PFNGLCREATESHADERPROC, CreateShader)      \
  X(PFNGLSHADERSOURCEPROC, ShaderSource) X(PFNGLCOMPILESHADERPROC, CompileShader)                          \
  X(PFNGLGETSHADERIVPROC, GetShaderiv) X(PFNGLGETSHADERINFOLOGPROC, GetShaderInfoLog)                      \
  X(PFNGLDELETESHADERPROC, DeleteShader) X(PFNGLCREATEPROGRAMPROC, CreateProgram)                          \
  X(PFNGLATTACHSHADERPROC, AttachShader) X(PFNGLLINKPROGRAMPROC, LinkProgram)                              \
  X(PFNGLGETPROGRAMIVPROC, GetProgramiv) X(PFNGLGETPROGRAMINFOLOGPROC, GetProgramInfoLog)                  \
  X(PFNGLDELETEPROGRAMPROC, DeleteProgram) X(PFNGLUSEPROGRAMPROC, UseProgram)                              \
  X(PFNGLGETUNIFORMLOCATIONPROC, GetUniformLocation) X(PFNGLUNIFORM1IPROC, Uniform1i)                      \
  X(PFNGLUNIFORM1FPROC, Uniform1f) X(PFNGLUNIFORM3FVPROC, Uniform3fv) X(PFNGLUNIFORM4FVPROC, Uniform4fv)   \
  X(PFNGLUNIFORMMATRIX4FVPROC, UniformMatrix4fv) X(PFNGLUNIFORMMATRIX3FVPROC, UniformMatrix3fv)           \
  X(PFNGLGENTEXTURESPROC, GenTextures)                                                                     \
  X(PFNGLBINDTEXTUREPROC, BindTexture) X(PFNGLTEXIMAGE2DPROC, TexImage2D)                                  \
  X(PFNGLTEXPARAMETERIPROC, TexParameteri) X(PFNGLTEXPARAMETERFVPROC, TexParameterfv)                      \
  X(PFNGLACTIVETEXTUREPROC, ActiveTexture) X(PFNGLDELETETEXTURESPROC, DeleteTextures)                      \
  X(PFNGLGENFRAMEBUFFERSPROC, GenFramebuffers) X(PFNGLBINDFRAMEBUFFERPROC, BindFramebuffer)                \
  X(PFNGLFRAMEBUFFERTEXTURE2DPROC, FramebufferTexture2D)                                                   \
  X(PFNGLCHECKFRAMEBUFFERSTATUSPROC, CheckFramebufferStatus)                                               \
  X(PFNGLDELETEFRAMEBUFFERSPROC, DeleteFramebuffers) X(PFNGLDRAWARRAYSPROC, DrawArrays)                    \
  X(PFNGLDRAWELEMENTSPROC, DrawElements)

struct GlApi {
#define STUNTMAN_GL_MEMBER(type, name) type name = nullptr;
  STUNTMAN_GL_FUNCTIONS(STUNTMAN_GL_MEMBER)
#undef STUNTMAN_GL_MEMBER

  // Loads every entry point; returns the name of the first one missing, or nullptr.
  const char* load(void* (*getProcAddress)(const char* name));
};

}  // namespace stuntman::render
