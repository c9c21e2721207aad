// A shared library opened by name when it is first needed, and the functions looked up in it:
// for what only the commands that draw use (OSMesa; GLFW for the viewer), so that the others
// never load it. Opened once and kept for the process's life (Mesa is not made to be unloaded).
#pragma once

#include <string>

namespace hullscope {

class RuntimeLibrary {
public:
    explicit RuntimeLibrary(const char* name);

    // Fills `entry` with the function `symbol`; one that is missing is named in error().
    template <class F> void find(F& entry, const char* symbol) { entry = reinterpret_cast<F>(address(symbol)); }
    // Opened, and every function asked for found.
    bool ok() const { return error_.empty() && missing_.empty(); }
    // "cannot load NAME (why)", or "NAME lacks f, g"; empty when ok().
    std::string error() const;

private:
    void* address(const char* symbol);

    void* handle_ = nullptr;
    std::string name_, error_, missing_;
};

}  // namespace hullscope
