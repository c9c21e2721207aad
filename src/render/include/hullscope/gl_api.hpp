// The OpenGL 3.3 core entry points hullscope uses, as a table filled from the context in use.
//
// Nothing here links against libGL: the table is filled from the context's own
// GetProcAddress (OSMesaGetProcAddress headless, glfwGetProcAddress in a window), so one
// program serves both, and the ImGui backend is compiled against the same table (see
// imgui_gl_loader.h) instead of its own loader, which reaches only libGL.so.1 through GLX.
#pragma once

#include <string>

#include <GL/glcorearb.h>

#include "hullscope/gl_proc.hpp"

namespace hullscope {

// X(TYPE, Name): the member `PFNGL<TYPE>PROC Name` loaded from "gl<Name>".
#define HULLSCOPE_GL_FUNCTIONS(X)                                                                  \
    X(ACTIVETEXTURE, ActiveTexture)                                                                \
    X(ATTACHSHADER, AttachShader)                                                                  \
    X(BINDBUFFER, BindBuffer)                                                                      \
    X(BINDFRAMEBUFFER, BindFramebuffer)                                                            \
    X(BINDRENDERBUFFER, BindRenderbuffer)                                                          \
    X(BINDSAMPLER, BindSampler)                                                                    \
    X(BINDTEXTURE, BindTexture)                                                                    \
    X(BINDVERTEXARRAY, BindVertexArray)                                                            \
    X(BLENDEQUATION, BlendEquation)                                                                \
    X(BLENDEQUATIONSEPARATE, BlendEquationSeparate)                                                \
    X(BLENDFUNC, BlendFunc)                                                                        \
    X(BLENDFUNCSEPARATE, BlendFuncSeparate)                                                        \
    X(BLITFRAMEBUFFER, BlitFramebuffer)                                                            \
    X(BUFFERDATA, BufferData)                                                                      \
    X(BUFFERSUBDATA, BufferSubData)                                                                \
    X(CHECKFRAMEBUFFERSTATUS, CheckFramebufferStatus)                                              \
    X(CLEAR, Clear)                                                                                \
    X(CLEARCOLOR, ClearColor)                                                                      \
    X(COMPILESHADER, CompileShader)                                                                \
    X(CREATEPROGRAM, CreateProgram)                                                                \
    X(CREATESHADER, CreateShader)                                                                  \
    X(CULLFACE, CullFace)                                                                          \
    X(DELETEBUFFERS, DeleteBuffers)                                                                \
    X(DELETEFRAMEBUFFERS, DeleteFramebuffers)                                                      \
    X(DELETEPROGRAM, DeleteProgram)                                                                \
    X(DELETERENDERBUFFERS, DeleteRenderbuffers)                                                    \
    X(DELETESHADER, DeleteShader)                                                                  \
    X(DELETETEXTURES, DeleteTextures)                                                              \
    X(DELETEVERTEXARRAYS, DeleteVertexArrays)                                                      \
    X(DEPTHFUNC, DepthFunc)                                                                        \
    X(DEPTHMASK, DepthMask)                                                                        \
    X(DETACHSHADER, DetachShader)                                                                  \
    X(DISABLE, Disable)                                                                            \
    X(DRAWARRAYS, DrawArrays)                                                                      \
    X(DRAWARRAYSINSTANCED, DrawArraysInstanced)                                                    \
    X(DRAWELEMENTS, DrawElements)                                                                  \
    X(DRAWELEMENTSBASEVERTEX, DrawElementsBaseVertex)                                              \
    X(ENABLE, Enable)                                                                              \
    X(ENABLEVERTEXATTRIBARRAY, EnableVertexAttribArray)                                            \
    X(FINISH, Finish)                                                                              \
    X(FRONTFACE, FrontFace)                                                                        \
    X(FRAMEBUFFERRENDERBUFFER, FramebufferRenderbuffer)                                            \
    X(GENBUFFERS, GenBuffers)                                                                      \
    X(GENFRAMEBUFFERS, GenFramebuffers)                                                            \
    X(GENRENDERBUFFERS, GenRenderbuffers)                                                          \
    X(GENTEXTURES, GenTextures)                                                                    \
    X(GENVERTEXARRAYS, GenVertexArrays)                                                            \
    X(GETATTRIBLOCATION, GetAttribLocation)                                                        \
    X(GETERROR, GetError)                                                                          \
    X(GETINTEGERV, GetIntegerv)                                                                    \
    X(GETPROGRAMINFOLOG, GetProgramInfoLog)                                                        \
    X(GETPROGRAMIV, GetProgramiv)                                                                  \
    X(GETSHADERINFOLOG, GetShaderInfoLog)                                                          \
    X(GETSHADERIV, GetShaderiv)                                                                    \
    X(GETSTRING, GetString)                                                                        \
    X(GETSTRINGI, GetStringi)                                                                      \
    X(GETUNIFORMLOCATION, GetUniformLocation)                                                      \
    X(ISENABLED, IsEnabled)                                                                        \
    X(LINKPROGRAM, LinkProgram)                                                                    \
    X(PIXELSTOREI, PixelStorei)                                                                    \
    X(POLYGONMODE, PolygonMode)                                                                    \
    X(READPIXELS, ReadPixels)                                                                      \
    X(RENDERBUFFERSTORAGE, RenderbufferStorage)                                                    \
    X(RENDERBUFFERSTORAGEMULTISAMPLE, RenderbufferStorageMultisample)                              \
    X(SCISSOR, Scissor)                                                                            \
    X(SHADERSOURCE, ShaderSource)                                                                  \
    X(TEXIMAGE2D, TexImage2D)                                                                      \
    X(TEXPARAMETERI, TexParameteri)                                                                \
    X(UNIFORM1F, Uniform1f)                                                                        \
    X(UNIFORM1I, Uniform1i)                                                                        \
    X(UNIFORM2F, Uniform2f)                                                                        \
    X(UNIFORM3F, Uniform3f)                                                                        \
    X(UNIFORMMATRIX4FV, UniformMatrix4fv)                                                          \
    X(USEPROGRAM, UseProgram)                                                                      \
    X(VERTEXATTRIBDIVISOR, VertexAttribDivisor)                                                    \
    X(VERTEXATTRIBPOINTER, VertexAttribPointer)                                                    \
    X(VIEWPORT, Viewport)

struct GlApi {
#define HULLSCOPE_GL_MEMBER(TYPE, Name) PFNGL##TYPE##PROC Name = nullptr;
    HULLSCOPE_GL_FUNCTIONS(HULLSCOPE_GL_MEMBER)
#undef HULLSCOPE_GL_MEMBER
    // glClipControl is GL 4.5; ImGui's backend calls it only when the context has 4.5.
    PFNGLCLIPCONTROLPROC ClipControl = nullptr;
};

// Fills every entry from get. On failure returns false and names the missing functions in
// *missing (space-separated).
bool load_gl_api(GlApi& api, GlGetProcAddress get, std::string* missing = nullptr);

}  // namespace hullscope
