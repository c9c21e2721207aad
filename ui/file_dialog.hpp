// A small file browser drawn with ImGui (Debian's GLFW has no native dialog): a path to type
// or paste, the folder's entries to click, Open.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace hullscope::ui {

class FileDialog {
public:
    void open();  // shows it on the next draw(), in the folder of the last file chosen
    // Draws it while shown; returns the path chosen, once.
    std::optional<std::string> draw();
    bool shown() const { return shown_ || opening_; }

private:
    void list(const std::string& folder);
    bool opening_ = false, shown_ = false, focus_ = false;
    std::string folder_, path_, error_;
    int listed_frame_ = 0;  // the frame the entries were listed in (a double-click spans it)
    struct Entry {
        std::string name;
        bool folder;
    };
    std::vector<Entry> entries_;
};

}  // namespace hullscope::ui
