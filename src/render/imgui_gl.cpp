// The GL table ImGui's OpenGL 3 backend calls through (imgui_gl_loader.h).
#include "hullscope/imgui_gl.hpp"

#include "imgui_gl_loader.h"

namespace hullscope {

const GlApi* imgui_gl = nullptr;

void set_imgui_gl_api(const GlApi& gl) { imgui_gl = &gl; }

}  // namespace hullscope
