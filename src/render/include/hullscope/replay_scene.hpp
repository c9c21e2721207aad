// The layer between the replay engine and the renderer: a replay's state at its current step
// as a Scene (what to draw) and an OverlayContent (caption, legend, labels). Nothing here
// knows how the state was computed; it reads Replay::State only.
#pragma once

#include <array>
#include <span>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "hullscope/camera.hpp"
#include "hullscope/overlay.hpp"
#include "hullscope/replay.hpp"
#include "hullscope/scene.hpp"

namespace hullscope {

// Marks a caller computed, in the input's coordinates (the viewer's query tool): points ringed
// and labelled, segments drawn over everything, and the legend's lines for them.
struct ExtraMarks {
    struct Point {
        Vec3 at;
        std::string label;
        Rgba color;
    };
    struct Line {
        Vec3 from, to;
        Rgba color;
    };
    std::vector<Point> points;
    std::vector<Line> lines;
    std::vector<LegendEntry> legend;
    bool empty() const { return points.empty() && lines.empty(); }
};

struct FrameOptions {
    bool point_labels = false;   // every point's index (best below a few hundred points)
    bool face_labels = false;    // every live face's id at its centroid
    bool compact = false;        // a small tile: the title only, no legend
    std::string source;          // the input's name for the caption ("" leaves it out)
    bool caption = true;         // the caption panel (title and lines); the legend stays
    bool speaker_notes = false;  // a line under the caption: the step in plain words (speaker_notes.hpp)

    // What to draw: the viewer's toggles. The defaults draw everything, as `render` does.
    std::array<bool, kPointStatusCount> point_status{true, true, true, true, true, false, true};  // by PointStatus
    bool faces = true;           // the filled faces
    bool edges = true;           // the faces' edges
    bool iteration = true;       // EP, the faces that see it, the horizon, the cone, merges, repairs
    bool horizon = true;         // the horizon, of the iteration (off: the rest of it without)
    bool conflict_lines = false; // a line from each outside point to its face's centre
    float face_opacity = 1.0f;   // scales the faces' alpha, 0 to 1
    // > 0: the face colour ramp ends at this step rather than the run's last, faces made after
    // it taking the ramp's last colour: a timeline that grows (the viewer's edits) does not
    // recolour the faces made before.
    std::size_t ramp_last_step = 0;
    // Every size in pixels (points, edges, marks) times this: 0.5 for a picture drawn at half
    // the size it is shown at (the viewer's, while a point is dragged), so that it looks the same.
    float pixel_scale = 1.0f;
    int selected_point = -1;     // ringed (the inspector's), -1 none
    int selected_face = -1;      // outlined, -1 none
    // Points drawn of each status but vertices (interior points: a fifth of it); past it only
    // every k-th is drawn and the legend says "1 in k drawn". The viewer lowers it while the
    // view moves: point sprites are the largest part of a software rasteriser's work.
    std::size_t point_budget = 150000;
    ExtraMarks extra;
};

// The point budget of the viewer's frame while the view moves (a drag, play, a step key). On
// the 10^5-point ball's middle step it draws 5,549 points where 25,000 drew 8,402, and
// llvmpipe's points layer takes 1.9-2.3 ms (two runs) where it took 3.0 (bench_render).
constexpr std::size_t kMovingPointBudget = 10000;

struct Frame {
    Scene scene;
    OverlayContent overlay;
    std::vector<char> drawn_points;  // per input point: 1 if the frame draws it (for picking)
    std::size_t vertex_count = 0;    // hull vertices at this step
};

// The colour frames mark an event's work with (EP, the visible faces, the horizon, the cone,
// merges, repairs), for lists of events beside the picture; a neutral grey for the rest.
Rgba event_color(const Event& e);

class ReplayScene {
public:
    explicit ReplayScene(const Replay& replay);

    // A frame of the replay's current step, its positions in `space` (see camera.hpp): build
    // it about the camera that will draw it (space()) for a picture exact at any zoom; without
    // one, about the centre of the points in units of their size.
    Frame build(const FrameOptions& options, const FrameSpace& space) const;
    Frame build(const FrameOptions& options = {}) const;
    // The space a frame for `camera` is built in.
    FrameSpace space(const Camera& camera) const { return frame_space(camera, bounds_); }
    // Frames the points (the sphere about their bounding box's centre) in a frame of width x
    // height pixels, clear of the caption and legend that build() puts on the left (or of the
    // title strip of a compact frame); a 2-D run is looked at down its plane's normal.
    Camera camera(int width, int height, bool compact = false) const;
    // The centre of the points' bounding box and the radius about it that holds them all, in
    // the input's coordinates (a camera's target is relative to the centre in JSON).
    const Sphere& bounds() const { return bounds_; }

private:
    const Replay& replay_;
    glm::dvec3 lo_{0.0}, hi_{0.0};
    Sphere bounds_;
};

// The face colour ramp, oldest to newest.
std::vector<Rgba> face_age_ramp();

}  // namespace hullscope
