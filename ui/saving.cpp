#include "saving.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>

#include <imgui.h>

#include "hullscope/gif_animation.hpp"
#include "hullscope/output_file.hpp"
#include "hullscope/text.hpp"
#include "run_export.hpp"
#include "widgets.hpp"

namespace hullscope::ui {

namespace {

// A name to offer for a file made from the run: its input's name without the extension, or
// the demo's or generator's, with anything but letters, digits, '.', '-' and '_' made '_'.
std::string file_stem(const RunRequest& request) {
    std::string name = request.name();
    if (request.source == RunRequest::Source::File) name = std::filesystem::path(name).stem().string();
    for (char& c : name)
        if (!std::isalnum(static_cast<unsigned char>(c)) && c != '.' && c != '-' && c != '_') c = '_';
    return name.empty() ? std::string("run") : name;
}


}  // namespace

// The size a picture is exported at: render's 1280x720, the view's, or 1920x1080.
std::pair<int, int> Saver::export_pixels(const SceneView& view) const {
    if (export_size_ == 1) {
        const ImVec2 scale = ImGui::GetIO().DisplayFramebufferScale;
        const Viewport& v = view.viewport();
        return {std::max(16, static_cast<int>(v.w * scale.x)), std::max(16, static_cast<int>(v.h * scale.y))};
    }
    return export_size_ == 2 ? std::pair{1920, 1080} : std::pair{1280, 720};
}

void Saver::ask(Session& s, const SceneView& view, SaveRequest request) {
    if (!s.run) return;
    saving_ = std::move(request);
    const std::string stem = file_stem(s.run->request), step = std::to_string(s.run->replay->step());
    switch (saving_.what) {
        case Saving::Trace: s.dialog.save("Save the run as a trace", stem + ".trace"); break;
        case Saving::Points:
            s.dialog.save("Save " + saving_.what_text + " (" + std::to_string(saving_.points.size()) +
                                  "): .txt, .off, .obj or .ply",
                              stem + "-points.txt");
            break;
        case Saving::Hull: s.dialog.save("Save the hull at step " + step + ": .off, .obj, .json or .hull", stem + "-step" + step + ".off"); break;
        case Saving::Screenshot: {
            const auto [w, h] = export_pixels(view);
            s.dialog.save("Save the picture of step " + step + " (" + std::to_string(w) + "x" + std::to_string(h) + ", PNG)",
                              stem + "-step" + step + ".png");
            break;
        }
        case Saving::Animation: {
            const auto [w, h] = export_pixels(view);
            s.dialog.save("Save steps " + std::to_string(animate_from_) + " to " + std::to_string(animate_to_) + " (" +
                                  std::to_string(w) + "x" + std::to_string(h) + ", " + number_text(animate_fps_, 3) +
                                  " fps, GIF)",
                              stem + "-steps" + std::to_string(animate_from_) + "-" + std::to_string(animate_to_) + ".gif");
            break;
        }
    }
}

void Saver::save_to(Session& s, SceneView& view, const std::string& path) {
    if (!s.run) return;
    const Replay& replay = *s.run->replay;
    try {
        switch (saving_.what) {
            case Saving::Trace:
                save_trace(path, replay, s.run->options);
                s.notify("wrote " + path + ": the run's " + std::to_string(replay.points().size()) + " points and " +
                           std::to_string(replay.log().size()) + " events",
                       false);
                break;
            case Saving::Points:
                save_points(path, replay, saving_.points, s.run->options.input_dimension);
                s.notify("wrote " + path + ": " + saving_.what_text + " (" + std::to_string(saving_.points.size()) + ")", false);
                break;
            case Saving::Screenshot: {
                const auto [w, h] = export_pixels(view);
                std::string error;
                view.export_text(as_shown_);
                const Image image = view.picture(s, w, h, as_shown_);
                view.export_text(true);
                if (!write_png(path, image, &error)) throw WriteError(error);
                s.notify("wrote " + path + ": step " + std::to_string(replay.step()) + " at " + std::to_string(w) + "x" +
                           std::to_string(h),
                       false);
                break;
            }
            case Saving::Animation: {
                // Frame by frame, the replay moved through the steps and back where it stood.
                const auto [w, h] = export_pixels(view);
                Replay& moving = *s.run->replay;
                const std::size_t stood = moving.step();
                const auto t0 = Clock::now();
                GifAnimation animation(path, w, h, animate_fps_);
                auto stand_back = [&] {
                    moving.seek(stood);
                    view.export_text(true);
                    s.frame_dirty = true;
                };
                view.export_text(as_shown_);
                try {
                    for (int k = animate_from_; k <= animate_to_; ++k) {
                        moving.seek(static_cast<std::size_t>(k));
                        animation.add(view.picture(s, w, h, as_shown_));
                    }
                } catch (...) {
                    stand_back();
                    throw;
                }
                stand_back();
                const std::size_t bytes = animation.finish();
                s.notify("wrote " + path + ": " + std::to_string(animation.frames()) + " frames at " + std::to_string(w) +
                           "x" + std::to_string(h) + ", " + std::to_string(bytes / 1024) + " KiB, in " +
                           number_text(ms_between(t0, Clock::now()) / 1000, 3) + " s",
                       false);
                break;
            }
            case Saving::Hull:
                save_hull(path, replay);
                s.notify("wrote " + path + ": the hull at step " + std::to_string(replay.step()) + " (" +
                           std::to_string(replay.state().face_count()) + " faces)",
                       false);
                break;
        }
    } catch (const std::exception& e) {
        s.notify(e.what(), true);
    }
}

void Saver::export_section(Session& s) {
    section("export");
    const char* sizes[] = {"1280x720, as `hullscope render`", "the view's size", "1920x1080"};
    ImGui::SetNextItemWidth(-1);
    ImGui::Combo("##export size", &export_size_, sizes, 3);
    ImGui::BeginDisabled(!s.run);
    if (ImGui::Button("screenshot (PNG)...", ImVec2(-1, 0))) s.ask_save(Saving::Screenshot);
    if (s.run) {
        const int last = static_cast<int>(s.run->replay->step_count() - 1);
        if (animate_to_ <= 0 || animate_to_ > last) animate_from_ = static_cast<int>(s.run->replay->step()),
                                                    animate_to_ = std::min(last, animate_from_ + 99);
        int range[2] = {animate_from_, animate_to_};
        ImGui::SetNextItemWidth(em(160));
        if (ImGui::InputInt2("steps", range)) {
            animate_from_ = std::clamp(range[0], 0, last);
            animate_to_ = std::clamp(range[1], animate_from_, last);
        }
        ImGui::SameLine();
        ImGui::SetNextItemWidth(em(60));
        ImGui::InputDouble("fps", &animate_fps_, 0, 0, "%g");
        animate_fps_ = std::isfinite(animate_fps_) ? std::clamp(animate_fps_, 0.5, 50.0) : 4;
    }
    if (ImGui::Button("animation of those steps (GIF)...", ImVec2(-1, 0))) s.ask_save(Saving::Animation);
    ImGui::Checkbox("the text as shown (its size, the notes)", &as_shown_);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("off: the caption as `hullscope render` draws it");
    ImGui::EndDisabled();
}

}  // namespace hullscope::ui
