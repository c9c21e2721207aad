#include "hullscope/speaker_notes.hpp"

#include <array>
#include <type_traits>

namespace hullscope {

namespace {

// The words that differ between a 2-D and a 3-D run.
struct Words {
    const char* face;    // "face" / "edge"
    const char* faces;
    const char* plane;   // "plane" / "line"
    const char* simplex; // "tetrahedron" / "triangle"
};

constexpr Words kWords3{"face", "faces", "plane", "tetrahedron"};
constexpr Words kWords2{"edge", "edges", "line", "triangle"};

std::string merge_note(const MergeEvent& e, const Words& w) {
    const std::string f = w.face, fs = w.faces, p = w.plane;
    switch (e.reason) {
        case MergeReason::Coplanar:
            return "Two neighbouring " + fs + " lie in one " + p + ", within the tolerance: they become one " + f +
                   ", so that the hull keeps no sliver between them.";
        case MergeReason::Concave:
            return "A corner of one " + f + " lies above its neighbour's " + p +
                   ": the edge between them bends inward, so the two are merged into one convex " + f + ".";
        case MergeReason::Inverted:
            return "The inverted " + f + " is merged into its neighbour: the repair that keeps every " + f +
                   " facing outward.";
    }
    return {};
}

}  // namespace

std::string speaker_note(const Event& event, int dimension) {
    const Words& w = dimension == 2 ? kWords2 : kWords3;
    const std::string f = w.face, fs = w.faces, p = w.plane;
    return std::visit(
        [&](const auto& e) -> std::string {
            using T = std::decay_t<decltype(e)>;
            if constexpr (std::is_same_v<T, StageEvent>) {
                if (e.kind == StageKind::Setup)
                    return "Setup: measure the points, fix the tolerance and build the first " + std::string(w.simplex) +
                           " from the most extreme points.";
                if (e.kind == StageKind::Iteration)
                    return "Iteration " + std::to_string(e.number) +
                           ": one more point becomes a hull vertex, and the hull grows to reach it.";
                if (e.kind == StageKind::Finish) return "No point is left outside: the hull is finished.";
                return "The next step: " + std::string(e.label) + ".";
            } else if constexpr (std::is_same_v<T, DimensionEvent>) {
                return "The points span " + std::to_string(e.dimension) +
                       " dimensions. Distances below the tolerance, derived from the points' size, count as zero.";
            } else if constexpr (std::is_same_v<T, DoneEvent>) {
                return "Done: " + std::to_string(e.vertices) + " vertices and " + std::to_string(e.faces) + " " + fs +
                       " after " + std::to_string(e.iterations) + " iterations; every point is inside or on the hull.";
            } else if constexpr (std::is_same_v<T, FacesCreatedEvent>) {
                return "The cone: each horizon edge and the new vertex make a new " + f +
                       ". The hull is closed again, now with the new vertex on it.";
            } else if constexpr (std::is_same_v<T, FacesChangedEvent>) {
                return "A " + f + " kept its place but changed its corners or its " + p + ".";
            } else if constexpr (std::is_same_v<T, FacesDeletedEvent>) {
                return "The " + fs + " that saw the new vertex are removed: they would lie inside the bigger hull.";
            } else if constexpr (std::is_same_v<T, PointsMovedEvent>) {
                if (e.status == PointStatus::Assigned)
                    return "Bookkeeping: each point that was outside a removed " + f + " goes to a new " + f +
                           " it lies above.";
                if (e.status == PointStatus::Interior)
                    return "Bookkeeping: these points are inside the hull now and are never looked at again.";
                if (e.status == PointStatus::Vertex) return "The point becomes a vertex of the hull.";
                if (e.status == PointStatus::Coplanar)
                    return "These points lie on a " + f + "'s " + p + ", within the tolerance: on the hull, not outside it.";
                return "Bookkeeping: points change their state.";
            } else if constexpr (std::is_same_v<T, PointsAddedEvent>) {
                return "New points join the input.";
            } else if constexpr (std::is_same_v<T, PointsRemovedEvent>) {
                return "Points leave the input.";
            } else if constexpr (std::is_same_v<T, SimplexSearchEvent>) {
                return "The first " + std::string(w.simplex) +
                       ": the two points farthest apart, then the point farthest from their line" +
                       (dimension == 2 ? std::string() : ", then the point farthest from their plane") +
                       ". Starting as large as possible leaves the fewest points outside.";
            } else if constexpr (std::is_same_v<T, ExtremePointEvent>) {
                return "Of the points outside this " + f + ", the farthest above its " + p +
                       " becomes the next hull vertex: the extreme point (EP).";
            } else if constexpr (std::is_same_v<T, VisibleFacesEvent>) {
                return "Every " + f + " the new vertex lies above can see it. They are found by walking from " + f +
                       " to neighbouring " + f + ".";
            } else if constexpr (std::is_same_v<T, HorizonEvent>) {
                if (dimension == 2)
                    return "The horizon: the two points where the visible edges meet the edges that stay.";
                return "The horizon: the loop of edges between the faces that see the new vertex and those that do not.";
            } else if constexpr (std::is_same_v<T, MergeEvent>) {
                return merge_note(e, w);
            } else if constexpr (std::is_same_v<T, InvertedFaceEvent>) {
                return "This new " + f + " faces the wrong way: a point known to be inside is not behind its " + p +
                       " (or the " + f + " has no area). It must be repaired.";
            } else {
                return {};
            }
        },
        event);
}

std::span<const GlossaryEntry> glossary() {
    static constexpr std::array<GlossaryEntry, 14> entries{{
        {"convex hull", "The smallest convex shape holding every point: a rubber band (2-D) or a shrink-wrap (3-D)."},
        {"simplex", "The first hull: a triangle (2-D) or a tetrahedron (3-D) of extreme points."},
        {"face", "A flat side of the hull (an edge in 2-D), with an outward normal and a plane."},
        {"outside point", "A point above some face's plane by more than the tolerance: not yet inside the hull."},
        {"conflict list", "The outside points a face keeps: each point belongs to one face it is above."},
        {"extreme point (EP)", "Of a face's outside points, the farthest above its plane; it must be a hull vertex."},
        {"visible face", "A face whose plane the extreme point is above: it cannot stay on the hull."},
        {"horizon", "The edges between visible and hidden faces: a closed loop (two points in 2-D)."},
        {"cone", "The new faces, one from each horizon edge to the extreme point."},
        {"tolerance", "The distance below which two things count as equal, derived from the input's size."},
        {"coplanar merge", "Two neighbouring faces within tolerance of one plane become one face."},
        {"inverted face", "A new face whose normal points inward: the interior reference point is not behind it."},
        {"interior point", "A point inside the hull: it is never looked at again."},
        {"iteration", "One extreme point added: visible faces, horizon, cone, merges, points reassigned."},
    }};
    return entries;
}

}  // namespace hullscope
