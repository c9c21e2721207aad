#include "glfw_api.hpp"

#include <dlfcn.h>

namespace hullscope::ui {

const GlfwApi* glfw_table = nullptr;

namespace {

constexpr const char* kGlfwLibrary = "libglfw.so.3";

}  // namespace

bool load_glfw(std::string* error) {
    static std::string failure;
    static const GlfwApi* loaded = []() -> const GlfwApi* {
        void* library = dlopen(kGlfwLibrary, RTLD_NOW | RTLD_LOCAL);
        if (!library) {
            const char* why = dlerror();
            failure = std::string("cannot load ") + kGlfwLibrary + (why ? std::string(" (") + why + ")" : "");
            return nullptr;
        }
        static GlfwApi api;
        std::string missing;
#define HULLSCOPE_GLFW_LOAD(Name)                                                          \
    api.Name = reinterpret_cast<decltype(api.Name)>(dlsym(library, "glfw" #Name));      \
    if (!api.Name) missing += (missing.empty() ? "glfw" : ", glfw") + std::string(#Name);
        HULLSCOPE_GLFW_FUNCTIONS(HULLSCOPE_GLFW_LOAD)
#undef HULLSCOPE_GLFW_LOAD
        if (!missing.empty()) {
            failure = std::string(kGlfwLibrary) + " lacks " + missing;
            return nullptr;
        }
        return &api;
    }();
    glfw_table = loaded;
    if (!loaded && error) *error = failure;
    return loaded != nullptr;
}

}  // namespace hullscope::ui
