// A GL 3.3 core context with no window and no display, for rendering to images.
//
// The renderer never sees which library made the context: it gets a GlApi filled from
// proc_address(). OSMesa is the implementation today; OSMesa was removed from Mesa 25.1, so an
// EGL surfaceless implementation (EGL_MESA_platform_surfaceless) is the one to add beside it,
// behind this same interface.
#pragma once

#include <memory>
#include <string>

#include "hullscope/gl_proc.hpp"  // not gl_api.hpp: glcorearb.h and OSMesa's gl.h clash

namespace hullscope {

class OffscreenContext {
public:
    virtual ~OffscreenContext() = default;
    // Makes the context current on this thread. False if the library refused.
    virtual bool make_current() = 0;
    virtual GlGetProcAddress proc_address() const = 0;
    virtual const char* backend() const = 0;  // "osmesa"
};

// A current 3.3 core context from the first backend that works, or null with *error saying
// why each failed.
std::unique_ptr<OffscreenContext> create_offscreen_context(std::string* error = nullptr);

}  // namespace hullscope
