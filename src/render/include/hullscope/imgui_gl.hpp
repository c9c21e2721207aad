// Dear ImGui's OpenGL 3 backend (target hullscope_imgui_gl3, built from libimgui-dev's sources)
// calls GL through a GlApi table instead of loading libGL.so.1 itself. A program that draws its
// own ImGui windows (the viewer, with GLFW) sets the table before ImGui_ImplOpenGL3_Init:
//
//   GlApi gl;  load_gl_api(gl, glfwGetProcAddress);  set_imgui_gl_api(gl);
//   ImGui_ImplOpenGL3_Init("#version 330 core");
#pragma once

#include "hullscope/gl_api.hpp"

namespace hullscope {

void set_imgui_gl_api(const GlApi& gl);  // kept by address: gl must outlive the backend's use

}  // namespace hullscope
