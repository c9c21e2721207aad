#include "hullscope/gl_api.hpp"

namespace hullscope {

bool load_gl_api(GlApi& api, GlGetProcAddress get, std::string* missing) {
    std::string absent;
#define HULLSCOPE_GL_LOAD(TYPE, Name)                                              \
    api.Name = reinterpret_cast<PFNGL##TYPE##PROC>(get("gl" #Name));               \
    if (!api.Name) absent += (absent.empty() ? "gl" : " gl") + std::string(#Name);
    HULLSCOPE_GL_FUNCTIONS(HULLSCOPE_GL_LOAD)
#undef HULLSCOPE_GL_LOAD
    api.ClipControl = reinterpret_cast<PFNGLCLIPCONTROLPROC>(get("glClipControl"));
    if (missing) *missing = absent;
    return absent.empty();
}

}  // namespace hullscope
