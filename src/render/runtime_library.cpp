#include "hullscope/runtime_library.hpp"

#include <dlfcn.h>

namespace hullscope {

RuntimeLibrary::RuntimeLibrary(const char* name) : name_(name) {
    handle_ = dlopen(name, RTLD_NOW | RTLD_LOCAL);
    if (!handle_) {
        const char* why = dlerror();
        error_ = "cannot load " + name_ + (why ? std::string(" (") + why + ")" : "");
    }
}

void* RuntimeLibrary::address(const char* symbol) {
    void* found = handle_ ? dlsym(handle_, symbol) : nullptr;
    if (handle_ && !found) missing_ += (missing_.empty() ? "" : ", ") + std::string(symbol);
    return found;
}

std::string RuntimeLibrary::error() const {
    if (!error_.empty()) return error_;
    return missing_.empty() ? std::string() : name_ + " lacks " + missing_;
}

}  // namespace hullscope
