// A small file browser drawn with ImGui (Debian's GLFW has no native dialog): a path to type
// or paste, the folder's entries to click, Open; or, to save, a name to type (a click on an
// entry takes its name), Save.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace hullscope::ui {

class FileDialog {
public:
    void open();  // shows it on the next draw(), in the folder of the last file chosen
    // Shows it to save: `title` says what ("Save the run as a trace"), `name` is the file name
    // offered (in the folder of the last file chosen).
    void save(std::string title, std::string name);
    // Draws it while shown; returns the path chosen, once.
    std::optional<std::string> draw();
    bool shown() const { return shown_ || opening_; }
    bool saving() const { return saving_; }  // of the dialog shown or last shown

private:
    void list(const std::string& folder);
    void show();
    bool opening_ = false, shown_ = false, focus_ = false, saving_ = false;
    std::string title_, folder_, path_, error_;
    int listed_frame_ = 0;  // the frame the entries were listed in (a double-click spans it)
    struct Entry {
        std::string name;
        bool folder;
    };
    std::vector<Entry> entries_;
};

}  // namespace hullscope::ui
