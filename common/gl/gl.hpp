// OpenGL 3.3 core functions, loaded through the active context's GetProcAddress.
//
// No libGL or libOpenGL is linked: with glvnd's dispatcher in the process, OSMesa's
// glGetString resolves to the dispatcher and returns NULL. Each function is a pointer in
// namespace hg::gl, named as in GL and brought into scope with a using-declaration, so
// lesson code reads `glClear(...)` while no symbol clashes with a GL library's exports.
#pragma once

#include <GL/glcorearb.h>  // Khronos typedefs (PFNGL...PROC) and enums, no prototypes

#include <string>

// X(type, name) for every GL function the project calls.
#define HG_GL_FUNCTIONS(X)                                                     \
  X(PFNGLGETSTRINGPROC, glGetString)                                           \
  X(PFNGLGETSTRINGIPROC, glGetStringi)                                         \
  X(PFNGLGETINTEGERVPROC, glGetIntegerv)                                       \
  X(PFNGLGETERRORPROC, glGetError)                                             \
  X(PFNGLISBUFFERPROC, glIsBuffer) /* the soak test counts live buffers */     \
  X(PFNGLENABLEPROC, glEnable)                                                 \
  X(PFNGLDISABLEPROC, glDisable)                                               \
  X(PFNGLVIEWPORTPROC, glViewport)                                             \
  X(PFNGLSCISSORPROC, glScissor)                                               \
  X(PFNGLCLEARCOLORPROC, glClearColor)                                         \
  X(PFNGLCLEARPROC, glClear)                                                   \
  X(PFNGLBLENDFUNCPROC, glBlendFunc)                                           \
  X(PFNGLDEPTHMASKPROC, glDepthMask)                                           \
  X(PFNGLDEPTHFUNCPROC, glDepthFunc)                                           \
  X(PFNGLDEPTHRANGEPROC, glDepthRange)                                         \
  X(PFNGLSTENCILFUNCPROC, glStencilFunc)                                       \
  X(PFNGLSTENCILOPPROC, glStencilOp)                                           \
  X(PFNGLSTENCILMASKPROC, glStencilMask)                                       \
  X(PFNGLPOLYGONOFFSETPROC, glPolygonOffset)                                   \
  X(PFNGLPIXELSTOREIPROC, glPixelStorei)                                       \
  X(PFNGLREADPIXELSPROC, glReadPixels)                                         \
  X(PFNGLREADBUFFERPROC, glReadBuffer)                                         \
  X(PFNGLFINISHPROC, glFinish)                                                 \
  X(PFNGLGENFRAMEBUFFERSPROC, glGenFramebuffers)                               \
  X(PFNGLDELETEFRAMEBUFFERSPROC, glDeleteFramebuffers)                         \
  X(PFNGLBINDFRAMEBUFFERPROC, glBindFramebuffer)                               \
  X(PFNGLFRAMEBUFFERRENDERBUFFERPROC, glFramebufferRenderbuffer)               \
  X(PFNGLCHECKFRAMEBUFFERSTATUSPROC, glCheckFramebufferStatus)                 \
  X(PFNGLBLITFRAMEBUFFERPROC, glBlitFramebuffer)                               \
  X(PFNGLGENRENDERBUFFERSPROC, glGenRenderbuffers)                             \
  X(PFNGLDELETERENDERBUFFERSPROC, glDeleteRenderbuffers)                       \
  X(PFNGLBINDRENDERBUFFERPROC, glBindRenderbuffer)                             \
  X(PFNGLRENDERBUFFERSTORAGEPROC, glRenderbufferStorage)                       \
  X(PFNGLRENDERBUFFERSTORAGEMULTISAMPLEPROC, glRenderbufferStorageMultisample) \
  X(PFNGLGETRENDERBUFFERPARAMETERIVPROC, glGetRenderbufferParameteriv)         \
  X(PFNGLCREATESHADERPROC, glCreateShader)                                     \
  X(PFNGLDELETESHADERPROC, glDeleteShader)                                     \
  X(PFNGLSHADERSOURCEPROC, glShaderSource)                                     \
  X(PFNGLCOMPILESHADERPROC, glCompileShader)                                   \
  X(PFNGLGETSHADERIVPROC, glGetShaderiv)                                       \
  X(PFNGLGETSHADERINFOLOGPROC, glGetShaderInfoLog)                             \
  X(PFNGLCREATEPROGRAMPROC, glCreateProgram)                                   \
  X(PFNGLDELETEPROGRAMPROC, glDeleteProgram)                                   \
  X(PFNGLATTACHSHADERPROC, glAttachShader)                                     \
  X(PFNGLLINKPROGRAMPROC, glLinkProgram)                                       \
  X(PFNGLGETPROGRAMIVPROC, glGetProgramiv)                                     \
  X(PFNGLGETPROGRAMINFOLOGPROC, glGetProgramInfoLog)                           \
  X(PFNGLUSEPROGRAMPROC, glUseProgram)                                         \
  X(PFNGLGETUNIFORMLOCATIONPROC, glGetUniformLocation)                         \
  X(PFNGLUNIFORM1IPROC, glUniform1i)                                           \
  X(PFNGLUNIFORM1FPROC, glUniform1f)                                           \
  X(PFNGLUNIFORM3FVPROC, glUniform3fv)                                         \
  X(PFNGLUNIFORM4FVPROC, glUniform4fv)                                         \
  X(PFNGLUNIFORMMATRIX3FVPROC, glUniformMatrix3fv)                             \
  X(PFNGLUNIFORMMATRIX4FVPROC, glUniformMatrix4fv)                             \
  X(PFNGLGENVERTEXARRAYSPROC, glGenVertexArrays)                               \
  X(PFNGLDELETEVERTEXARRAYSPROC, glDeleteVertexArrays)                         \
  X(PFNGLBINDVERTEXARRAYPROC, glBindVertexArray)                               \
  X(PFNGLGENBUFFERSPROC, glGenBuffers)                                         \
  X(PFNGLDELETEBUFFERSPROC, glDeleteBuffers)                                   \
  X(PFNGLBINDBUFFERPROC, glBindBuffer)                                         \
  X(PFNGLBUFFERDATAPROC, glBufferData)                                         \
  X(PFNGLVERTEXATTRIBPOINTERPROC, glVertexAttribPointer)                       \
  X(PFNGLENABLEVERTEXATTRIBARRAYPROC, glEnableVertexAttribArray)               \
  X(PFNGLDRAWARRAYSPROC, glDrawArrays)                                         \
  X(PFNGLDRAWELEMENTSPROC, glDrawElements)                                     \
  X(PFNGLDEBUGMESSAGECALLBACKPROC, glDebugMessageCallback)                     \
  X(PFNGLDEBUGMESSAGECONTROLPROC, glDebugMessageControl)

namespace hg::gl {

#define HG_GL_DECLARE(type, name) extern type name;
HG_GL_FUNCTIONS(HG_GL_DECLARE)
#undef HG_GL_DECLARE

using ProcResolver = void (*(*)(const char*))();

// Fills every pointer above through `resolve` (eglGetProcAddress or OSMesaGetProcAddress).
// Both resolvers return non-NULL for unknown names, so capabilities are decided from
// GL_VERSION and the extension list, never from a pointer.
void load(ProcResolver resolve);

bool has_extension(const char* name);

// "GL_OUT_OF_MEMORY", "GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT", ...: errors and
// glCheckFramebufferStatus results by name, as the spec writes them.
const char* error_name(GLenum error);
// Compiles and links a vertex and a fragment shader from GLSL source; a ResourceError
// naming `what` and the driver's log (on one line) if either fails.
GLuint link_program(const char* vertex_source, const char* fragment_source,
                    const std::string& what);
const char* framebuffer_status_name(GLenum status);

// Throws ResourceError naming the call site and the GL error (with the last
// KHR_debug message where the context has one) if a GL error is pending. Compiled to
// nothing unless HOMOGEN_GL_CHECKS is defined (debug builds).
void check_site(const char* file, int line);

// Turns on KHR_debug's synchronous output where the context offers it (debug builds).
void enable_debug_output();

}  // namespace hg::gl

#define HG_GL_USING(type, name) using hg::gl::name;
HG_GL_FUNCTIONS(HG_GL_USING)
#undef HG_GL_USING

#ifdef HOMOGEN_GL_CHECKS
#define HG_GL_CHECK() ::hg::gl::check_site(__FILE__, __LINE__)
#else
#define HG_GL_CHECK() ((void)0)
#endif
