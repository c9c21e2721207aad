// How a GL context hands out its entry points (OSMesaGetProcAddress, glfwGetProcAddress, ...).
#pragma once

namespace hullscope {

using GlProc = void (*)();
using GlGetProcAddress = GlProc (*)(const char* name);

}  // namespace hullscope
