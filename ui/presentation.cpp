#include "presentation.hpp"

#include <algorithm>
#include <cmath>

#include <imgui_impl_opengl3.h>

#include "hullscope/overlay.hpp"
#include "hullscope/speaker_notes.hpp"
#include "hullscope/text.hpp"
#include "glfw_loader.h"
#include "widgets.hpp"

namespace hullscope::ui {

namespace {

constexpr float kMinScale = 1, kMaxScale = 3, kScaleStep = 0.25f;
constexpr Rgba kLightViewBackground{236, 238, 242, 255};

// ImGui's fonts at `size` pixels: the caption's font, or ImGui's own when the build has none.
void build_fonts(float size) {
    ImGuiIO& io = ImGui::GetIO();
    io.Fonts->Clear();
    std::span<const unsigned char> font = overlay_font();
    ImFontConfig config;
    if (font.empty()) {  // as ImGui's own default: no oversampling, snapped to pixels
        config.SizePixels = std::round(13.0f * size / 15.0f);
        config.OversampleH = config.OversampleV = 1;
        config.PixelSnapH = true;
        io.Fonts->AddFontDefault(&config);
        return;
    }
    config.FontDataOwnedByAtlas = false;
    config.OversampleH = config.OversampleV = 1;
    config.PixelSnapH = true;
    io.Fonts->AddFontFromMemoryTTF(const_cast<unsigned char*>(font.data()), static_cast<int>(font.size()), size, &config);
}

}  // namespace

Presentation::Presentation(bool present, double ui_scale) : active_(present) {
    if (ui_scale > 0) (present ? present_scale_ : normal_scale_) = std::clamp(static_cast<float>(ui_scale), kMinScale, kMaxScale);
}

float Presentation::wanted_scale() const {
    return (active_ ? present_scale_ : normal_scale_) * content_scale_;
}

// Framebuffer pixels a window point: 1 on X11, 2 on a Retina display (where ImGui already
// draws in points and the content scale is that same 2).
float Presentation::pixel_ratio() const {
    int w = 0, fw = 0;
    glfwGetWindowSize(window_, &w, nullptr);
    glfwGetFramebufferSize(window_, &fw, nullptr);
    return w > 0 && fw > 0 ? std::max(1.0f, static_cast<float>(fw) / static_cast<float>(w)) : 1.0f;
}

// The fonts rasterised at the text's size in pixels, drawn at 1/ratio of it in points; the
// caption (drawn in pixels) at the scale itself.
void Presentation::apply_scale(SceneView& view, float scale) {
    ratio_ = pixel_ratio();
    build_fonts(15.0f * scale);
    ImGui::GetIO().FontGlobalScale = 1.0f / ratio_;
    view.set_text_scale(scale);
    applied_scale_ = scale;
}

void Presentation::start(GLFWwindow* window, SceneView& view) {
    window_ = window;
    float x = 1, y = 1;
    glfwGetWindowContentScale(window_, &x, &y);
    content_scale_ = std::clamp(std::max(x, y), 1.0f, 4.0f);
    apply_scale(view, wanted_scale());
    ImGui_ImplOpenGL3_CreateDeviceObjects();  // the font texture, for the viewer's font filter
    applied_light_ = light_[active_];
    apply_style();
    view.set_background(applied_light_ ? std::optional<Rgba>(kLightViewBackground) : std::nullopt);
    if (active_) set_fullscreen(true);
}

void Presentation::before_frame(Session& s, SceneView& view) {
    if (view.frame_options().speaker_notes != active_) view.frame_options().speaker_notes = active_, s.frame_dirty = true;
    const float want = wanted_scale();
    const bool light = light_[active_];
    if (want == applied_scale_ && light == applied_light_) return;
    if (want != applied_scale_) {
        ImGui_ImplOpenGL3_DestroyFontsTexture();
        apply_scale(view, want);
        ImGui_ImplOpenGL3_CreateFontsTexture();
        atlas_rebuilt_ = true;
    }
    applied_light_ = light;
    apply_style();
    view.set_background(light ? std::optional<Rgba>(kLightViewBackground) : std::nullopt);
    s.frame_dirty = s.view_dirty = true;
}

// The style from scratch, its sizes at the scale (ScaleAllSizes compounds when repeated).
void Presentation::apply_style() {
    ImGuiStyle style;
    if (applied_light_) ImGui::StyleColorsLight(&style);
    else ImGui::StyleColorsDark(&style);
    style.WindowRounding = 0, style.FrameRounding = 3, style.WindowBorderSize = 0;
    style.ScaleAllSizes(scale());
    ImGui::GetStyle() = style;
    // The fixed panels draw no background (ImGuiWindowFlags_NoBackground): the window is
    // cleared to the colour theirs made over it. Their textured, blended quads over most of a
    // 1400x860 window took llvmpipe about 2.5 ms a frame, of the 6 ms ImGui's drawing took.
    const ImVec4 bg = style.Colors[ImGuiCol_WindowBg];
    const ImVec4 under = applied_light_ ? ImVec4(0.92f, 0.93f, 0.95f, 1.0f) : ImVec4(0.06f, 0.07f, 0.09f, 1.0f);
    auto over = [&](float a, float b) { return a * bg.w + b * (1 - bg.w); };
    background_ = ImVec4(over(bg.x, under.x), over(bg.y, under.y), over(bg.z, under.z), 1.0f);
}

void Presentation::set_active(bool on) {
    if (on == active_) return;
    active_ = on;
    set_fullscreen(on);
}

// Fullscreen on the primary monitor at its mode; back to the window's place and size after.
void Presentation::set_fullscreen(bool on) {
    if (!window_ || on == fullscreen_) return;
    if (on) {
        GLFWmonitor* monitor = glfwGetPrimaryMonitor();
        const GLFWvidmode* mode = monitor ? glfwGetVideoMode(monitor) : nullptr;
        if (!mode) return;  // no monitor to fill: presentation mode in the window as it is
        glfwGetWindowPos(window_, &windowed_[0], &windowed_[1]);
        glfwGetWindowSize(window_, &windowed_[2], &windowed_[3]);
        glfwSetWindowMonitor(window_, monitor, 0, 0, mode->width, mode->height, mode->refreshRate);
    } else {
        glfwSetWindowMonitor(window_, nullptr, windowed_[0], windowed_[1], windowed_[2], windowed_[3], 0);
    }
    fullscreen_ = on;
}

bool Presentation::key(int key) {
    float& scale = active_ ? present_scale_ : normal_scale_;
    switch (key) {
        case GLFW_KEY_P: set_active(!active_); return true;
        case GLFW_KEY_EQUAL:
        case GLFW_KEY_KP_ADD: scale = std::min(kMaxScale, scale + kScaleStep); return true;
        case GLFW_KEY_MINUS:
        case GLFW_KEY_KP_SUBTRACT: scale = std::max(kMinScale, scale - kScaleStep); return true;
        case GLFW_KEY_L: light_[active_] = !light_[active_]; return true;
        case GLFW_KEY_F1: glossary_open_ = !glossary_open_; return true;
        // A clicker's Esc (its "blank screen" button) closes the glossary and nothing else:
        // it neither quits nor leaves presentation mode.
        case GLFW_KEY_ESCAPE: glossary_open_ = false; return true;
        default: return false;
    }
}

void Presentation::layout(Session& s, TimelinePanel& timeline, SceneView& view, const std::function<void()>& split) {
    const ImGuiViewport* vp = ImGui::GetMainViewport();
    const float timeline_h = TimelinePanel::height();
    view.set_viewport({0, 0, vp->Size.x, std::max(64.0f, vp->Size.y - timeline_h)});
    split();
    ImGui::SetNextWindowPos(ImVec2(0, vp->Size.y - timeline_h));
    ImGui::SetNextWindowSize(ImVec2(vp->Size.x, timeline_h));
    if (ImGui::Begin("##presenting timeline", nullptr, kFixedPanel | ImGuiWindowFlags_NoTitleBar)) timeline.draw(s);
    ImGui::End();
    // No status bar while presenting: a notice or an error shows over the view's foot a while.
    if (!s.message_shown()) return;
    ImGui::SetNextWindowPos(ImVec2(em(10), vp->Size.y - timeline_h - em(10)), ImGuiCond_Always, ImVec2(0, 1));
    ImGui::SetNextWindowSize(ImVec2(std::min(vp->Size.x - em(20), em(900)), 0));
    if (ImGui::Begin("##presenting message", nullptr,
                     ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings |
                         ImGuiWindowFlags_NoFocusOnAppearing | ImGuiWindowFlags_NoInputs)) {
        if (s.message_is_error) ImGui::PushStyleColor(ImGuiCol_Text, kErrorText);
        text_wrapped(s.message);
        if (s.message_is_error) ImGui::PopStyleColor();
    }
    ImGui::End();
}

void Presentation::menu() {
    if (ImGui::MenuItem("Presentation mode", "P", active_)) set_active(!active_);
    // Items, not a slider: each step rebuilds the fonts, which would move a slider under the mouse.
    float& scale = active_ ? present_scale_ : normal_scale_;
    const std::string now = "text at " + number_text(scale, 3) + "x";
    ImGui::TextDisabled("%s", now.c_str());
    if (ImGui::MenuItem("Larger text", "+", false, scale < kMaxScale)) scale = std::min(kMaxScale, scale + kScaleStep);
    if (ImGui::MenuItem("Smaller text", "-", false, scale > kMinScale)) scale = std::max(kMinScale, scale - kScaleStep);
    if (ImGui::MenuItem("Light theme", "L", light_[active_])) light_[active_] = !light_[active_];
    if (ImGui::MenuItem("Glossary", "F1", glossary_open_)) glossary_open_ = !glossary_open_;
}

void Presentation::glossary() {
    if (!glossary_open_) return;
    const ImGuiViewport* vp = ImGui::GetMainViewport();
    ImGui::SetNextWindowPos(ImVec2(vp->Size.x * 0.5f, vp->Size.y * 0.5f), ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
    ImGui::SetNextWindowSize(ImVec2(std::min(vp->Size.x - 40, 44 * ImGui::GetFontSize()), 0), ImGuiCond_Always);
    if (ImGui::Begin("Glossary (F1 or Esc closes)", &glossary_open_,
                     ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoSavedSettings)) {
        if (ImGui::BeginTable("glossary", 2, ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerH)) {
            ImGui::TableSetupColumn("term", ImGuiTableColumnFlags_WidthFixed, 11 * ImGui::GetFontSize());
            ImGui::TableSetupColumn("meaning", ImGuiTableColumnFlags_WidthStretch);
            for (const GlossaryEntry& e : hullscope::glossary()) {
                ImGui::TableNextRow();
                ImGui::TableNextColumn();
                ImGui::TextUnformatted(e.term.data(), e.term.data() + e.term.size());
                ImGui::TableNextColumn();
                ImGui::PushTextWrapPos(0);
                ImGui::TextUnformatted(e.meaning.data(), e.meaning.data() + e.meaning.size());
                ImGui::PopTextWrapPos();
            }
            ImGui::EndTable();
        }
    }
    ImGui::End();
}

}  // namespace hullscope::ui
