#pragma once
// The GL entry points phongd calls, in one table filled through the active
// backend's GetProcAddress. Calling gl* symbols directly would bind whichever
// of libOSMesa and libGL the linker saw first; a table per context does not.
#include <GL/glcorearb.h>

#include <string>

namespace phongd {

class GLContext;

#define PHONGD_GL_FUNCTIONS(X)                                                   \
    X(PFNGLGETERRORPROC, GetError)                                               \
    X(PFNGLGETSTRINGPROC, GetString)                                             \
    X(PFNGLGETSTRINGIPROC, GetStringi)                                           \
    X(PFNGLGETINTEGERVPROC, GetIntegerv)                                         \
    X(PFNGLVIEWPORTPROC, Viewport)                                               \
    X(PFNGLSCISSORPROC, Scissor)                                                 \
    X(PFNGLCLEARCOLORPROC, ClearColor)                                           \
    X(PFNGLCLEARPROC, Clear)                                                     \
    X(PFNGLCLEARDEPTHPROC, ClearDepth)                                           \
    X(PFNGLENABLEPROC, Enable)                                                   \
    X(PFNGLDISABLEPROC, Disable)                                                 \
    X(PFNGLDEPTHFUNCPROC, DepthFunc)                                             \
    X(PFNGLFRONTFACEPROC, FrontFace)                                             \
    X(PFNGLCULLFACEPROC, CullFace)                                               \
    X(PFNGLPIXELSTOREIPROC, PixelStorei)                                         \
    X(PFNGLREADBUFFERPROC, ReadBuffer)                                           \
    X(PFNGLREADPIXELSPROC, ReadPixels)                                           \
    X(PFNGLFINISHPROC, Finish)                                                   \
    X(PFNGLGENBUFFERSPROC, GenBuffers)                                           \
    X(PFNGLDELETEBUFFERSPROC, DeleteBuffers)                                     \
    X(PFNGLBINDBUFFERPROC, BindBuffer)                                           \
    X(PFNGLBUFFERDATAPROC, BufferData)                                           \
    X(PFNGLBUFFERSUBDATAPROC, BufferSubData)                                     \
    X(PFNGLBINDBUFFERBASEPROC, BindBufferBase)                                   \
    X(PFNGLGENVERTEXARRAYSPROC, GenVertexArrays)                                 \
    X(PFNGLDELETEVERTEXARRAYSPROC, DeleteVertexArrays)                           \
    X(PFNGLBINDVERTEXARRAYPROC, BindVertexArray)                                 \
    X(PFNGLENABLEVERTEXATTRIBARRAYPROC, EnableVertexAttribArray)                 \
    X(PFNGLVERTEXATTRIBPOINTERPROC, VertexAttribPointer)                         \
    X(PFNGLDRAWELEMENTSPROC, DrawElements)                                       \
    X(PFNGLCREATESHADERPROC, CreateShader)                                       \
    X(PFNGLSHADERSOURCEPROC, ShaderSource)                                       \
    X(PFNGLCOMPILESHADERPROC, CompileShader)                                     \
    X(PFNGLGETSHADERIVPROC, GetShaderiv)                                         \
    X(PFNGLGETSHADERINFOLOGPROC, GetShaderInfoLog)                               \
    X(PFNGLDELETESHADERPROC, DeleteShader)                                       \
    X(PFNGLCREATEPROGRAMPROC, CreateProgram)                                     \
    X(PFNGLATTACHSHADERPROC, AttachShader)                                       \
    X(PFNGLLINKPROGRAMPROC, LinkProgram)                                         \
    X(PFNGLGETPROGRAMIVPROC, GetProgramiv)                                       \
    X(PFNGLGETPROGRAMINFOLOGPROC, GetProgramInfoLog)                             \
    X(PFNGLDELETEPROGRAMPROC, DeleteProgram)                                     \
    X(PFNGLUSEPROGRAMPROC, UseProgram)                                           \
    X(PFNGLGETUNIFORMLOCATIONPROC, GetUniformLocation)                           \
    X(PFNGLUNIFORM1IPROC, Uniform1i)                                             \
    X(PFNGLUNIFORM1FPROC, Uniform1f)                                             \
    X(PFNGLUNIFORM3FVPROC, Uniform3fv)                                           \
    X(PFNGLUNIFORM4FVPROC, Uniform4fv)                                           \
    X(PFNGLGETUNIFORMBLOCKINDEXPROC, GetUniformBlockIndex)                       \
    X(PFNGLUNIFORMBLOCKBINDINGPROC, UniformBlockBinding)                         \
    X(PFNGLUNIFORM1IVPROC, Uniform1iv)                                           \
    X(PFNGLUNIFORM4IVPROC, Uniform4iv)                                           \
    X(PFNGLUNIFORMMATRIX3FVPROC, UniformMatrix3fv)                               \
    X(PFNGLUNIFORMMATRIX4FVPROC, UniformMatrix4fv)                               \
    X(PFNGLGENFRAMEBUFFERSPROC, GenFramebuffers)                                 \
    X(PFNGLDELETEFRAMEBUFFERSPROC, DeleteFramebuffers)                           \
    X(PFNGLBINDFRAMEBUFFERPROC, BindFramebuffer)                                 \
    X(PFNGLFRAMEBUFFERRENDERBUFFERPROC, FramebufferRenderbuffer)                 \
    X(PFNGLCHECKFRAMEBUFFERSTATUSPROC, CheckFramebufferStatus)                   \
    X(PFNGLBLITFRAMEBUFFERPROC, BlitFramebuffer)                                 \
    X(PFNGLGENRENDERBUFFERSPROC, GenRenderbuffers)                               \
    X(PFNGLDELETERENDERBUFFERSPROC, DeleteRenderbuffers)                         \
    X(PFNGLBINDRENDERBUFFERPROC, BindRenderbuffer)                               \
    X(PFNGLRENDERBUFFERSTORAGEMULTISAMPLEPROC, RenderbufferStorageMultisample)  \
    X(PFNGLGENTEXTURESPROC, GenTextures)                                         \
    X(PFNGLDELETETEXTURESPROC, DeleteTextures)                                   \
    X(PFNGLBINDTEXTUREPROC, BindTexture)                                         \
    X(PFNGLACTIVETEXTUREPROC, ActiveTexture)                                     \
    X(PFNGLTEXIMAGE2DPROC, TexImage2D)                                           \
    X(PFNGLTEXPARAMETERIPROC, TexParameteri)

struct GLFunctions {
#define PHONGD_GL_MEMBER(type, name) type name = nullptr;
    PHONGD_GL_FUNCTIONS(PHONGD_GL_MEMBER)
#undef PHONGD_GL_MEMBER

    // Loads every entry point from the context, which must be current.
    // Throws ContextError naming the first one missing.
    explicit GLFunctions(const GLContext& context);
};

// Throws RenderError when glGetError reports one: always where failure is
// plausible (allocation), and after each step in debug builds (PHONGD_GL_CHECK).
void checkGLError(const GLFunctions& gl, const char* where);

#ifdef NDEBUG
#define PHONGD_GL_CHECK(gl, where) ((void)0)
#else
#define PHONGD_GL_CHECK(gl, where) ::phongd::checkGLError(gl, where)
#endif

}  // namespace phongd
