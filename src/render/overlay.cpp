#include "hullscope/overlay.hpp"

#include <algorithm>
#include <cmath>

#include <imgui.h>
#include <imgui_impl_opengl3.h>

#include "embedded.hpp"
#include "hullscope/imgui_gl.hpp"

namespace hullscope {

namespace {

ImU32 im(Rgba c, float alpha = 1.0f) {
    return IM_COL32(c.r, c.g, c.b, static_cast<int>(c.a * alpha));
}

constexpr ImU32 kText = IM_COL32(232, 235, 240, 255);
constexpr ImU32 kDimText = IM_COL32(170, 176, 186, 255);
constexpr ImU32 kPanel = IM_COL32(12, 14, 18, 200);
constexpr ImU32 kNotesText = IM_COL32(255, 226, 150, 255);  // warm: the notes are not the caption

// Makes `context` current for its lifetime and then restores the caller's: the viewer has an
// ImGui context of its own for its panels.
class ContextScope {
public:
    explicit ContextScope(ImGuiContext* context) : previous_(ImGui::GetCurrentContext()) {
        if (context) ImGui::SetCurrentContext(context);
    }
    ~ContextScope() { ImGui::SetCurrentContext(previous_); }
    ContextScope(const ContextScope&) = delete;
    ContextScope& operator=(const ContextScope&) = delete;
    void forget(ImGuiContext* destroyed) {
        if (previous_ == destroyed) previous_ = nullptr;
    }

private:
    ImGuiContext* previous_;
};

}  // namespace

std::span<const unsigned char> overlay_font() { return embedded::font(); }

struct Overlay::Impl {
    const GlApi& gl;
    ImGuiContext* context = nullptr;
    ImFont* body = nullptr;
    ImFont* title = nullptr;
    ImFont* small = nullptr;
    float scale = 1;
    explicit Impl(const GlApi& g) : gl(g) {}
    void add_fonts();
};

// The three sizes (caption lines, titles, small labels) at the scale; the atlas is made again
// by the backend's next frame.
void Overlay::Impl::add_fonts() {
    ImGuiIO& io = ImGui::GetIO();
    io.Fonts->Clear();
    std::span<const unsigned char> font = embedded::font();
    if (!font.empty()) {
        ImFontConfig config;
        config.FontDataOwnedByAtlas = false;  // the bytes are static
        config.OversampleH = 2;
        void* data = const_cast<unsigned char*>(font.data());
        const int size = static_cast<int>(font.size());
        body = io.Fonts->AddFontFromMemoryTTF(data, size, 15.0f * scale, &config);
        title = io.Fonts->AddFontFromMemoryTTF(data, size, 19.0f * scale, &config);
        small = io.Fonts->AddFontFromMemoryTTF(data, size, 12.0f * scale, &config);
    } else {
        ImFontConfig config;  // as ImGui's own default: no oversampling, snapped to pixels
        config.SizePixels = 13.0f * scale;
        config.OversampleH = config.OversampleV = 1;
        config.PixelSnapH = true;
        body = title = small = io.Fonts->AddFontDefault(&config);
    }
}

Overlay::Overlay(const GlApi& gl) : impl_(std::make_unique<Impl>(gl)) {
    Impl& m = *impl_;
    IMGUI_CHECKVERSION();
    ContextScope scope(nullptr);
    m.context = ImGui::CreateContext();
    ImGui::SetCurrentContext(m.context);
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;  // no imgui.ini beside the images
    io.LogFilename = nullptr;
    m.add_fonts();
    set_imgui_gl_api(gl);
    ImGui_ImplOpenGL3_Init("#version 330 core");
}

Overlay::~Overlay() {
    Impl& m = *impl_;
    ContextScope scope(m.context);
    scope.forget(m.context);
    set_imgui_gl_api(m.gl);
    ImGui_ImplOpenGL3_Shutdown();
    ImGui::DestroyContext(m.context);
}

float Overlay::scale() const { return impl_->scale; }

void Overlay::set_scale(float scale) {
    Impl& m = *impl_;
    scale = std::clamp(scale, 1.0f, 4.0f);
    if (scale == m.scale) return;
    ContextScope scope(m.context);
    set_imgui_gl_api(m.gl);
    m.scale = scale;
    ImGui_ImplOpenGL3_DestroyFontsTexture();
    m.add_fonts();
    ImGui_ImplOpenGL3_CreateFontsTexture();
}

void Overlay::draw(const OverlayContent& c, const Camera& camera, int width, int height) {
    Impl& m = *impl_;
    const float k = m.scale;  // every length below, at 1 for render's pictures
    ContextScope scope(m.context);
    set_imgui_gl_api(m.gl);
    ImGuiIO& io = ImGui::GetIO();
    io.DisplaySize = ImVec2(static_cast<float>(width), static_cast<float>(height));
    io.DeltaTime = 1.0f / 60.0f;  // fixed: nothing here animates, and frames must not vary
    ImGui_ImplOpenGL3_NewFrame();
    ImGui::NewFrame();
    ImDrawList& dl = *ImGui::GetForegroundDrawList();

    const glm::mat4 vp =
        view_transform(camera, static_cast<double>(width) / static_cast<double>(height), c.space).view_projection;
    // Only what the picture could show: in the depth range (nothing behind or at the eye) and
    // within a view's width of the view.
    auto project = [&](glm::vec3 p, ImVec2& out) {
        const glm::vec4 clip = vp * glm::vec4(p, 1.0f);
        if (!(clip.w > 0 && std::abs(clip.z) <= clip.w && std::abs(clip.x) <= 2 * clip.w &&
              std::abs(clip.y) <= 2 * clip.w))
            return false;
        out = ImVec2((clip.x / clip.w * 0.5f + 0.5f) * width, (0.5f - clip.y / clip.w * 0.5f) * height);
        return true;
    };

    // Arrows: a chevron at the middle of each segment, in screen space.
    for (const Arrow& a : c.arrows) {
        ImVec2 pa, pb;
        if (!project(a.a, pa) || !project(a.b, pb)) continue;
        float dx = pb.x - pa.x, dy = pb.y - pa.y;
        const float len = std::sqrt(dx * dx + dy * dy);
        if (len < 12 * k) continue;
        dx /= len, dy /= len;
        const float s = (c.compact ? 5.0f : 8.0f) * k;
        const ImVec2 tip((pa.x + pb.x) / 2 + dx * s, (pa.y + pb.y) / 2 + dy * s);
        const ImVec2 l(tip.x - dx * 2 * s - dy * s, tip.y - dy * 2 * s + dx * s);
        const ImVec2 r(tip.x - dx * 2 * s + dy * s, tip.y - dy * 2 * s - dx * s);
        dl.AddTriangleFilled(tip, l, r, IM_COL32(0, 0, 0, 200));
        const ImVec2 l2(tip.x - dx * 1.6f * s - dy * 0.7f * s, tip.y - dy * 1.6f * s + dx * 0.7f * s);
        const ImVec2 r2(tip.x - dx * 1.6f * s + dy * 0.7f * s, tip.y - dy * 1.6f * s - dx * 0.7f * s);
        dl.AddTriangleFilled(ImVec2(tip.x - dx * k, tip.y - dy * k), l2, r2, im(a.color));
    }

    // Labels beside their points.
    for (const Label& label : c.labels) {
        ImVec2 p;
        if (!project(label.position, p)) continue;
        ImFont* font = label.bold ? m.body : m.small;
        const ImVec2 size = font->CalcTextSizeA(font->FontSize, 1e9f, 0, label.text.c_str());
        ImVec2 at(p.x + (label.bold ? 13.0f : 5.0f) * k, p.y - size.y - (label.bold ? 6.0f : 2.0f) * k);
        // One that would run past the right side goes to the left of its point, if it fits there.
        if (const float left = 2 * p.x - at.x - size.x; at.x + size.x > width && left >= 0) at.x = left;
        if (label.bold)
            dl.AddRectFilled(ImVec2(at.x - 4 * k, at.y - 2 * k), ImVec2(at.x + size.x + 4 * k, at.y + size.y + 2 * k),
                             kPanel, 4.0f * k);
        else
            dl.AddText(font, font->FontSize, ImVec2(at.x + k, at.y + k), IM_COL32(0, 0, 0, 200),
                       label.text.c_str());
        dl.AddText(font, font->FontSize, at, im(label.color), label.text.c_str());
    }

    // The caption: a panel at the top left.
    const float pad = (c.compact ? 5.0f : 10.0f) * k;
    float x = pad, y = pad;
    if (c.compact && !c.title.empty()) {
        const ImVec2 size = m.small->CalcTextSizeA(m.small->FontSize, 1e9f, 0, c.title.c_str());
        dl.AddRectFilled(ImVec2(0, 0), ImVec2(size.x + 2 * pad, size.y + 2 * pad), kPanel, 0.0f);
        dl.AddText(m.small, m.small->FontSize, ImVec2(pad, pad), kText, c.title.c_str());
    } else if (!c.compact) {
        // Measure, then draw the panel behind the lines (none without a caption).
        if (!c.title.empty() || !c.caption.empty()) {
            const ImVec2 t = m.title->CalcTextSizeA(m.title->FontSize, 1e9f, 0, c.title.c_str());
            float w = t.x, h = t.y + 4 * k;
            for (const std::string& line : c.caption) {
                const ImVec2 s = m.body->CalcTextSizeA(m.body->FontSize, 1e9f, 0, line.c_str());
                w = std::max(w, s.x);
                h += s.y + 2 * k;
            }
            dl.AddRectFilled(ImVec2(x - 6 * k, y - 5 * k), ImVec2(x + w + 8 * k, y + h + 4 * k), kPanel, 5.0f * k);
            dl.AddText(m.title, m.title->FontSize, ImVec2(x, y), kText, c.title.c_str());
            y += t.y + 4 * k;
            for (const std::string& line : c.caption) {
                dl.AddText(m.body, m.body->FontSize, ImVec2(x, y), kDimText, line.c_str());
                y += m.body->FontSize + 2 * k;
            }
            y += 14 * k;
        }
        // The speaker's notes: a plain sentence, wrapped to the picture.
        if (!c.notes.empty()) {
            const float wrap = std::min(static_cast<float>(width) - 2 * pad - 16 * k, 40 * m.body->FontSize);
            const ImVec2 s = m.body->CalcTextSizeA(m.body->FontSize, 1e9f, wrap, c.notes.c_str());
            dl.AddRectFilled(ImVec2(x - 6 * k, y - 5 * k), ImVec2(x + s.x + 8 * k, y + s.y + 4 * k), kPanel, 5.0f * k);
            dl.AddText(m.body, m.body->FontSize, ImVec2(x, y), kNotesText, c.notes.c_str(), nullptr, wrap);
            y += s.y + 14 * k;
        }

        // The legend: a mark and a label a line.
        if (!c.legend.empty() || !c.ramp.empty()) {
            const float line_h = m.body->FontSize + 5 * k;
            float lw = 0;
            for (const LegendEntry& e : c.legend)
                lw = std::max(lw, m.body->CalcTextSizeA(m.body->FontSize, 1e9f, 0, e.label.c_str()).x);
            const float ramp_w = 160 * k, mark_w = 26 * k;
            if (!c.ramp.empty())
                lw = std::max(lw, std::max(ramp_w - mark_w, m.body->CalcTextSizeA(m.body->FontSize, 1e9f, 0,
                                                                                  c.ramp_title.c_str()).x - mark_w));
            float lh = c.legend.size() * line_h + (c.ramp.empty() ? 0 : line_h * 2 + 16 * k);
            dl.AddRectFilled(ImVec2(x - 6 * k, y - 6 * k), ImVec2(x + mark_w + lw + 8 * k, y + lh + 2 * k), kPanel, 5.0f * k);
            for (const LegendEntry& e : c.legend) {
                const ImVec2 mid(x + 9 * k, y + line_h / 2 - k);
                switch (e.mark) {
                case LegendEntry::Mark::Dot:
                    dl.AddCircleFilled(mid, 5.0f * k, im(e.color), 16);
                    dl.AddCircle(mid, 5.0f * k, IM_COL32(0, 0, 0, 160), 16, 1.0f * k);
                    break;
                case LegendEntry::Mark::Ring:
                    dl.AddCircleFilled(mid, 7.0f * k, im(e.color), 20);
                    dl.AddCircle(mid, 7.0f * k, IM_COL32(0, 0, 0, 255), 20, 2.0f * k);
                    break;
                case LegendEntry::Mark::Line:
                    dl.AddLine(ImVec2(x, mid.y), ImVec2(x + 18 * k, mid.y), im(e.color), 3.5f * k);
                    break;
                case LegendEntry::Mark::Swatch:
                    dl.AddRectFilled(ImVec2(x + k, mid.y - 6 * k), ImVec2(x + 17 * k, mid.y + 6 * k), im(e.color), 2.0f * k);
                    break;
                }
                dl.AddText(m.body, m.body->FontSize, ImVec2(x + mark_w, y + k), kText, e.label.c_str());
                y += line_h;
            }
            if (!c.ramp.empty()) {
                y += 8 * k;
                dl.AddText(m.body, m.body->FontSize, ImVec2(x, y), kText, c.ramp_title.c_str());
                y += line_h;
                const float bw = std::max(ramp_w, lw + mark_w);
                const int n = static_cast<int>(c.ramp.size());
                for (int i = 0; i + 1 < n; ++i) {
                    const float x0 = x + bw * i / (n - 1), x1 = x + bw * (i + 1) / (n - 1);
                    dl.AddRectFilledMultiColor(ImVec2(x0, y), ImVec2(x1, y + 10 * k), im(c.ramp[i]),
                                               im(c.ramp[i + 1]), im(c.ramp[i + 1]), im(c.ramp[i]));
                }
                y += 12 * k;
                dl.AddText(m.small, m.small->FontSize, ImVec2(x, y), kDimText, c.ramp_low.c_str());
                const float hw = m.small->CalcTextSizeA(m.small->FontSize, 1e9f, 0, c.ramp_high.c_str()).x;
                dl.AddText(m.small, m.small->FontSize, ImVec2(x + bw - hw, y), kDimText, c.ramp_high.c_str());
            }
        }
    }

    ImGui::Render();
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

}  // namespace hullscope
