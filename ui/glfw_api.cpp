#include "glfw_api.hpp"

#include "hullscope/runtime_library.hpp"

namespace hullscope::ui {

const GlfwApi* glfw_table = nullptr;

bool load_glfw(std::string* error) {
    static std::string failure;
    static const GlfwApi* loaded = []() -> const GlfwApi* {
        static RuntimeLibrary library("libglfw.so.3");
        static GlfwApi api;
#define HULLSCOPE_GLFW_LOAD(Name) library.find(api.Name, "glfw" #Name);
        HULLSCOPE_GLFW_FUNCTIONS(HULLSCOPE_GLFW_LOAD)
#undef HULLSCOPE_GLFW_LOAD
        failure = library.error();
        return library.ok() ? &api : nullptr;
    }();
    glfw_table = loaded;
    if (!loaded && error) *error = failure;
    return loaded != nullptr;
}

}  // namespace hullscope::ui
