// Force-included (-include) into Dear ImGui's imgui_impl_opengl3.cpp, compiled with
// IMGUI_IMPL_OPENGL_LOADER_CUSTOM: its gl* calls go through the GlApi table of the context in
// use (set by the overlay before ImGui_ImplOpenGL3_Init), not through libGL.so.1 and GLX.
#pragma once

#include "hullscope/gl_api.hpp"

namespace hullscope {
// The table ImGui's backend calls through; set while an overlay is initialised or drawn.
extern const GlApi* imgui_gl;
}  // namespace hullscope

#define glActiveTexture           (hullscope::imgui_gl->ActiveTexture)
#define glAttachShader            (hullscope::imgui_gl->AttachShader)
#define glBindBuffer              (hullscope::imgui_gl->BindBuffer)
#define glBindSampler             (hullscope::imgui_gl->BindSampler)
#define glBindTexture             (hullscope::imgui_gl->BindTexture)
#define glBindVertexArray         (hullscope::imgui_gl->BindVertexArray)
#define glBlendEquation           (hullscope::imgui_gl->BlendEquation)
#define glBlendEquationSeparate   (hullscope::imgui_gl->BlendEquationSeparate)
#define glBlendFuncSeparate       (hullscope::imgui_gl->BlendFuncSeparate)
#define glBufferData              (hullscope::imgui_gl->BufferData)
#define glBufferSubData           (hullscope::imgui_gl->BufferSubData)
#define glClipControl             (hullscope::imgui_gl->ClipControl)
#define glCompileShader           (hullscope::imgui_gl->CompileShader)
#define glCreateProgram           (hullscope::imgui_gl->CreateProgram)
#define glCreateShader            (hullscope::imgui_gl->CreateShader)
#define glDeleteBuffers           (hullscope::imgui_gl->DeleteBuffers)
#define glDeleteProgram           (hullscope::imgui_gl->DeleteProgram)
#define glDeleteShader            (hullscope::imgui_gl->DeleteShader)
#define glDeleteTextures          (hullscope::imgui_gl->DeleteTextures)
#define glDeleteVertexArrays      (hullscope::imgui_gl->DeleteVertexArrays)
#define glDetachShader            (hullscope::imgui_gl->DetachShader)
#define glDisable                 (hullscope::imgui_gl->Disable)
#define glDrawElements            (hullscope::imgui_gl->DrawElements)
#define glDrawElementsBaseVertex  (hullscope::imgui_gl->DrawElementsBaseVertex)
#define glEnable                  (hullscope::imgui_gl->Enable)
#define glEnableVertexAttribArray (hullscope::imgui_gl->EnableVertexAttribArray)
#define glGenBuffers              (hullscope::imgui_gl->GenBuffers)
#define glGenTextures             (hullscope::imgui_gl->GenTextures)
#define glGenVertexArrays         (hullscope::imgui_gl->GenVertexArrays)
#define glGetAttribLocation       (hullscope::imgui_gl->GetAttribLocation)
#define glGetIntegerv             (hullscope::imgui_gl->GetIntegerv)
#define glGetProgramInfoLog       (hullscope::imgui_gl->GetProgramInfoLog)
#define glGetProgramiv            (hullscope::imgui_gl->GetProgramiv)
#define glGetShaderInfoLog        (hullscope::imgui_gl->GetShaderInfoLog)
#define glGetShaderiv             (hullscope::imgui_gl->GetShaderiv)
#define glGetString               (hullscope::imgui_gl->GetString)
#define glGetStringi              (hullscope::imgui_gl->GetStringi)
#define glGetUniformLocation      (hullscope::imgui_gl->GetUniformLocation)
#define glIsEnabled               (hullscope::imgui_gl->IsEnabled)
#define glLinkProgram             (hullscope::imgui_gl->LinkProgram)
#define glPixelStorei             (hullscope::imgui_gl->PixelStorei)
#define glPolygonMode             (hullscope::imgui_gl->PolygonMode)
#define glScissor                 (hullscope::imgui_gl->Scissor)
#define glShaderSource            (hullscope::imgui_gl->ShaderSource)
#define glTexImage2D              (hullscope::imgui_gl->TexImage2D)
#define glTexParameteri           (hullscope::imgui_gl->TexParameteri)
#define glUniform1i               (hullscope::imgui_gl->Uniform1i)
#define glUniformMatrix4fv        (hullscope::imgui_gl->UniformMatrix4fv)
#define glUseProgram              (hullscope::imgui_gl->UseProgram)
#define glVertexAttribPointer     (hullscope::imgui_gl->VertexAttribPointer)
#define glViewport                (hullscope::imgui_gl->Viewport)
