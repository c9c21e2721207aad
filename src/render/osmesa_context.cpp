// The OSMesa implementation of OffscreenContext. libOSMesa (and LLVM, which it links) is
// opened when the first context is made, not at start-up, so that the commands that draw
// nothing do not load it: its few entry points are looked up in it by name.

#include <string>

#include <GL/osmesa.h>

#include "hullscope/offscreen_context.hpp"
#include "hullscope/runtime_library.hpp"

namespace hullscope {

namespace {

// The OSMesa functions used, typed from the header's declarations (which are never linked).
struct OsMesaApi {
    decltype(&::OSMesaCreateContextAttribs) CreateContextAttribs = nullptr;
    decltype(&::OSMesaMakeCurrent) MakeCurrent = nullptr;
    decltype(&::OSMesaDestroyContext) DestroyContext = nullptr;
    decltype(&::OSMesaGetProcAddress) GetProcAddress = nullptr;
};

// Opened once, when the first context is made. Null, with `error` saying why, when the library
// or one of its functions is missing.
const OsMesaApi* osmesa(std::string& error) {
    static std::string failure;
    static const OsMesaApi* api = []() -> const OsMesaApi* {
        static RuntimeLibrary library("libOSMesa.so.8");
        static OsMesaApi loaded;
        library.find(loaded.CreateContextAttribs, "OSMesaCreateContextAttribs");
        library.find(loaded.MakeCurrent, "OSMesaMakeCurrent");
        library.find(loaded.DestroyContext, "OSMesaDestroyContext");
        library.find(loaded.GetProcAddress, "OSMesaGetProcAddress");
        failure = library.error();
        return library.ok() ? &loaded : nullptr;
    }();
    if (!api) error = failure;
    return api;
}

// A context exists only once osmesa() has succeeded.
const OsMesaApi& loaded_osmesa() {
    std::string unused;
    return *osmesa(unused);
}

GlProc osmesa_proc(const char* name) {
    return reinterpret_cast<GlProc>(loaded_osmesa().GetProcAddress(name));
}

class OsMesaContext final : public OffscreenContext {
public:
    explicit OsMesaContext(OSMesaContext context) : context_(context) {}
    ~OsMesaContext() override {
        const OsMesaApi& api = loaded_osmesa();
        api.MakeCurrent(nullptr, nullptr, 0, 0, 0);  // release the framebuffer before the context
        api.DestroyContext(context_);
    }
    OsMesaContext(const OsMesaContext&) = delete;
    OsMesaContext& operator=(const OsMesaContext&) = delete;

    bool make_current() override {
        // OSMesa needs a colour buffer to make a context current. Frames are drawn into
        // framebuffer objects of their own size, so this one stays 1x1 and unused.
        return loaded_osmesa().MakeCurrent(context_, pixel_, GL_UNSIGNED_BYTE, 1, 1) == GL_TRUE;
    }
    GlGetProcAddress proc_address() const override { return &osmesa_proc; }
    const char* backend() const override { return "osmesa"; }

private:
    OSMesaContext context_;
    unsigned char pixel_[4] = {};
};

// The default OSMesa context is a compatibility profile of at most 3.0; the renderer's
// shaders are GLSL 3.30 core, so ask for that profile and version explicitly.
std::unique_ptr<OffscreenContext> create_osmesa(std::string& error) {
    const OsMesaApi* api = osmesa(error);
    if (!api) return nullptr;
    const int attribs[] = {OSMESA_FORMAT,                OSMESA_RGBA,
                           OSMESA_DEPTH_BITS,            24,
                           OSMESA_STENCIL_BITS,          0,
                           OSMESA_ACCUM_BITS,            0,
                           OSMESA_PROFILE,               OSMESA_CORE_PROFILE,
                           OSMESA_CONTEXT_MAJOR_VERSION, 3,
                           OSMESA_CONTEXT_MINOR_VERSION, 3,
                           0};
    OSMesaContext raw = api->CreateContextAttribs(attribs, nullptr);
    if (!raw) {
        error = "OSMesaCreateContextAttribs refused a 3.3 core profile context";
        return nullptr;
    }
    auto context = std::make_unique<OsMesaContext>(raw);
    if (!context->make_current()) {
        error = "OSMesaMakeCurrent failed";
        return nullptr;
    }
    return context;
}

}  // namespace

std::unique_ptr<OffscreenContext> create_offscreen_context(std::string* error) {
    std::string why;
    // An EGL surfaceless backend would be tried here first, falling back to OSMesa.
    if (auto context = create_osmesa(why)) return context;
    if (error) *error = "no off-screen OpenGL 3.3 context: " + why;
    return nullptr;
}

}  // namespace hullscope

#if defined(__SANITIZE_ADDRESS__)
// LeakSanitizer, in sanitizer builds of every program that renders: OSMesaMakeCurrent keeps a
// record of each colour buffer it is given on a global list that Mesa 22 never frees (480 bytes
// a context, OSMesaDestroyContext included). Only allocations made inside libOSMesa itself are
// ignored, so leaks of ours are still reported.
extern "C" const char* __lsan_default_suppressions() { return "leak:libOSMesa.so\n"; }
#endif
