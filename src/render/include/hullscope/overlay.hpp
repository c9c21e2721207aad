// Text and 2-D marks over a rendered frame: caption, legend, colour bar, labels, arrows. Drawn
// with Dear ImGui's draw lists through its OpenGL 3 backend, which calls GL through the same
// GlApi table as the renderer (so it works in an OSMesa context as in a window).
#pragma once

#include <memory>
#include <span>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "hullscope/camera.hpp"
#include "hullscope/gl_api.hpp"
#include "hullscope/scene.hpp"

namespace hullscope {

struct LegendEntry {
    enum class Mark { Dot, Ring, Line, Swatch } mark = Mark::Dot;
    Rgba color;
    std::string label;
};

struct Label {                 // text beside a 3-D point
    glm::vec3 position;
    std::string text;
    Rgba color{235, 238, 243, 255};
    bool bold = false;         // the larger font, on a dark plate
};

struct Arrow {                 // a chevron halfway along a -> b, pointing at b
    glm::vec3 a, b;
    Rgba color;
};

struct OverlayContent {
    FrameSpace space;                   // what the labels' and arrows' positions are relative to
    std::string title;                  // the first caption line, in the larger font
    std::vector<std::string> caption;   // further lines under it
    std::vector<LegendEntry> legend;
    // A colour bar: stops from left (oldest) to right (newest), with end labels.
    std::vector<Rgba> ramp;
    std::string ramp_title, ramp_low, ramp_high;
    std::vector<Label> labels;
    std::vector<Arrow> arrows;
    bool compact = false;               // small frames (contact sheet tiles): the title only
    // Under the caption, wrapped: what the step does in plain words (presentation mode).
    std::string notes;
};

// The TrueType font of the captions (DejaVu Sans, embedded at build time); empty when the
// build found none. The viewer's panels use it too.
std::span<const unsigned char> overlay_font();

class Overlay {
public:
    explicit Overlay(const GlApi& gl);  // makes an ImGui context and its font atlas
    ~Overlay();
    Overlay(const Overlay&) = delete;
    Overlay& operator=(const Overlay&) = delete;

    // Draws over the framebuffer bound, whose size is width x height.
    void draw(const OverlayContent& content, const Camera& camera, int width, int height);
    // Text and marks at `scale` times their size (1 to 4; a lecture hall's screen), the fonts
    // rasterised again at that size rather than magnified.
    void set_scale(float scale);
    float scale() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace hullscope
