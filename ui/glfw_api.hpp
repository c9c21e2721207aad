// GLFW, opened when the viewer opens its window rather than at start-up, so that the commands
// that draw nothing never load it, nor X11 through it. The viewer and Dear ImGui's GLFW backend
// call it through this table (by way of glfw_loader.h's macros), as the renderer calls OpenGL.
#pragma once

#include <string>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

namespace hullscope::ui {

// X(Name): the member `Name` for glfw<Name>, every GLFW function the viewer and the backend call.
#define HULLSCOPE_GLFW_FUNCTIONS(X)                                \
    X(CreateStandardCursor)                                        \
    X(CreateWindow)                                                \
    X(DestroyCursor)                                               \
    X(DestroyWindow)                                               \
    X(GetClipboardString)                                          \
    X(GetCursorPos)                                                \
    X(GetFramebufferSize)                                          \
    X(GetInputMode)                                                \
    X(GetJoystickAxes)                                             \
    X(GetJoystickButtons)                                          \
    X(GetMouseButton)                                              \
    X(GetProcAddress)                                              \
    X(GetTime)                                                     \
    X(GetWindowAttrib)                                             \
    X(GetWindowSize)                                               \
    X(GetWindowUserPointer)                                        \
    X(GetPrimaryMonitor)                                          \
    X(GetVideoMode)                                               \
    X(GetWindowContentScale)                                      \
    X(GetWindowPos)                                               \
    X(SetWindowMonitor)                                           \
    X(Init)                                                        \
    X(MakeContextCurrent)                                          \
    X(PollEvents)                                                  \
    X(SetCharCallback)                                             \
    X(SetClipboardString)                                          \
    X(SetCursor)                                                   \
    X(SetCursorEnterCallback)                                      \
    X(SetCursorPos)                                                \
    X(SetDropCallback)                                             \
    X(SetErrorCallback)                                            \
    X(SetInputMode)                                                \
    X(SetKeyCallback)                                              \
    X(SetMonitorCallback)                                          \
    X(SetMouseButtonCallback)                                      \
    X(SetScrollCallback)                                           \
    X(SetWindowFocusCallback)                                      \
    X(SetWindowShouldClose)                                        \
    X(SetWindowTitle)                                              \
    X(SetWindowUserPointer)                                        \
    X(SwapBuffers)                                                 \
    X(SwapInterval)                                                \
    X(Terminate)                                                   \
    X(WaitEventsTimeout)                                           \
    X(WindowHint)                                                  \
    X(WindowShouldClose)                                           \

struct GlfwApi {
#define HULLSCOPE_GLFW_MEMBER(Name) decltype(&::glfw##Name) Name = nullptr;
    HULLSCOPE_GLFW_FUNCTIONS(HULLSCOPE_GLFW_MEMBER)
#undef HULLSCOPE_GLFW_MEMBER
};

// The table, loaded from libglfw.so.3 on the first call and kept; false, with *error saying
// what is missing, when the library or one of its functions cannot be found.
bool load_glfw(std::string* error);

// The loaded table (load_glfw must have succeeded).
extern const GlfwApi* glfw_table;

}  // namespace hullscope::ui
