#include "file_dialog.hpp"

#include "widgets.hpp"

#include <algorithm>
#include <filesystem>
#include <system_error>
#include <utility>

#include <imgui.h>
#include <imgui_stdlib.h>

namespace hullscope::ui {

namespace fs = std::filesystem;

void FileDialog::open() {
    saving_ = false;
    title_ = "Open a point file or trace";
    path_.clear();
    show();
}

void FileDialog::save(std::string title, std::string name) {
    saving_ = true;
    title_ = std::move(title);
    path_ = std::move(name);
    show();
}

void FileDialog::show() {
    opening_ = true;
    focus_ = true;
    std::error_code ec;
    if (folder_.empty()) folder_ = fs::current_path(ec).string();
    list(folder_);
}

void FileDialog::list(const std::string& folder) {
    entries_.clear();
    error_.clear();
    std::error_code ec;
    fs::directory_iterator it(folder, fs::directory_options::skip_permission_denied, ec);
    if (ec) {
        error_ = "cannot list " + folder + ": " + ec.message();
        return;
    }
    folder_ = fs::path(folder).lexically_normal().string();
    if (folder_.size() > 1 && folder_.back() == '/') folder_.pop_back();  // so that "../" goes up
    // Stepped with an error code: a folder that changes while listed must not throw.
    for (; !ec && it != fs::directory_iterator(); it.increment(ec)) {
        const std::string name = it->path().filename().string();
        if (name.empty() || name[0] == '.') continue;
        std::error_code dir_ec;
        entries_.push_back({name, it->is_directory(dir_ec)});
    }
    listed_frame_ = ImGui::GetFrameCount();
    // Folders first, then by name: the same order every time.
    std::sort(entries_.begin(), entries_.end(), [](const Entry& a, const Entry& b) {
        return a.folder != b.folder ? a.folder : a.name < b.name;
    });
}

std::optional<std::string> FileDialog::draw() {
    // One id whatever the title, so that a title of its own does not make another popup.
    const std::string id = title_ + "###file dialog";
    if (opening_) {
        ImGui::OpenPopup(id.c_str());
        opening_ = false;
        shown_ = true;
    }
    std::optional<std::string> chosen;
    const ImGuiViewport* vp = ImGui::GetMainViewport();
    ImGui::SetNextWindowPos(ImVec2(vp->Size.x * 0.5f, vp->Size.y * 0.45f), ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
    ImGui::SetNextWindowSize(ImVec2(em(640), em(440)), ImGuiCond_Appearing);
    if (!ImGui::BeginPopupModal(id.c_str(), &shown_)) return chosen;
    ImGui::TextDisabled("%s", folder_.c_str());
    if (focus_) ImGui::SetKeyboardFocusHere(), focus_ = false;
    ImGui::SetNextItemWidth(-em(80));
    const bool enter = ImGui::InputText("##path", &path_, ImGuiInputTextFlags_EnterReturnsTrue);
    ImGui::SameLine();
    const bool button = ImGui::Button(saving_ ? "Save" : "Open", ImVec2(-1, 0));
    if ((enter || button) && !path_.empty()) {
        fs::path p(path_);
        if (p.is_relative()) p = fs::path(folder_) / p;
        std::error_code ec;
        if (fs::is_directory(p, ec)) {
            list(p.lexically_normal().string());
            path_.clear();
            focus_ = true;
        } else {
            chosen = p.lexically_normal().string();
            folder_ = p.parent_path().lexically_normal().string();
            path_.clear();
            shown_ = false;
            ImGui::CloseCurrentPopup();
        }
    }
    if (!error_.empty()) ImGui::TextColored(ImVec4(1, 0.45f, 0.45f, 1), "%s", error_.c_str());
    ImGui::BeginChild("entries", ImVec2(0, -4), true);
    if (ImGui::Selectable("../")) list(fs::path(folder_).parent_path().string());
    for (const Entry& e : entries_) {
        const std::string label = e.folder ? e.name + "/" : e.name;
        if (ImGui::Selectable(label.c_str(), path_ == e.name, ImGuiSelectableFlags_AllowDoubleClick)) {
            if (e.folder) {
                list((fs::path(folder_) / e.name).string());
                break;  // the entries changed under the loop
            }
            const bool again = path_ == e.name;  // the double-click's first click was on this entry
            path_ = e.name;
            // Saving, a click only takes the name: writing over a file wants the Save button.
            if (!saving_ && ImGui::IsMouseDoubleClicked(0) && again && ImGui::GetFrameCount() > listed_frame_ + 1) {
                chosen = (fs::path(folder_) / e.name).string();
                shown_ = false;
                ImGui::CloseCurrentPopup();
            }
        }
    }
    ImGui::EndChild();
    ImGui::EndPopup();
    return chosen;
}

}  // namespace hullscope::ui
