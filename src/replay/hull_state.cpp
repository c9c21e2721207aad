#include "hullscope/hull_state.hpp"

#include <algorithm>

namespace hullscope {

namespace {
}  // namespace

HullState::HullState(std::size_t point_count)
    : status_(point_count, PointStatus::Unprocessed), assigned_(point_count, -1) {}

bool HullState::face_live(int face) const {
    return face >= 0 && face < static_cast<int>(live_.size()) && live_[face];
}

std::vector<int> HullState::live_faces() const {
    std::vector<int> out;
    for (std::size_t f = 0; f < live_.size(); ++f)
        if (live_[f]) out.push_back(static_cast<int>(f));
    return out;
}

std::vector<int> HullState::vertices() const {
    std::vector<int> out;
    for (std::size_t p = 0; p < status_.size(); ++p)
        if (status_[p] == PointStatus::Vertex) out.push_back(static_cast<int>(p));
    return out;
}

void HullState::create(int face, std::span<const int> polygon) {
    if (face >= static_cast<int>(polygons_.size())) {
        polygons_.resize(face + 1);
        live_.resize(face + 1, 0);
    }
    polygons_[face].assign(polygon.begin(), polygon.end());
    live_[face] = 1;
}

void HullState::remove_face(int face) {
    if (!face_live(face)) return;
    live_[face] = 0;
    polygons_[face].clear();
}

void HullState::apply(const Event& event) {
    std::visit(Overloaded{
        [&](const DimensionEvent& e) {
            // The fallbacks without faces: the hull is the two end points, or the one point.
            std::size_t hull = e.fallback == Fallback::Segment ? 2 : e.fallback == Fallback::Point ? 1 : 0;
            for (std::size_t i = 0; i < std::min(hull, e.points.size()); ++i)
                if (e.points[i] >= 0 && static_cast<std::size_t>(e.points[i]) < status_.size())
                    status_[e.points[i]] = PointStatus::Vertex;
        },
        [&](const InitialSimplexEvent& e) {
            const std::size_t stride = e.faces.empty() ? 3 : e.face_vertices.size() / e.faces.size();
            for (std::size_t i = 0; i < e.faces.size(); ++i)
                create(e.faces[i], e.face_vertices.subspan(stride * i, stride));
            for (int p : e.points) status_[p] = PointStatus::Vertex;
        },
        [&](const ExtremePointEvent& e) {
            status_[e.point] = PointStatus::Vertex;
            assigned_[e.point] = -1;
        },
        [](const VisibleFacesEvent&) {},
        [](const HorizonEvent&) {},
        [&](const NewFacesEvent& e) {
            for (int f : e.deleted_faces) remove_face(f);
            const std::size_t stride = e.faces.empty() ? 3 : e.face_vertices.size() / e.faces.size();
            for (std::size_t i = 0; i < e.faces.size(); ++i)
                create(e.faces[i], e.face_vertices.subspan(stride * i, stride));
            for (int v : e.removed_vertices) status_[v] = PointStatus::Interior;
        },
        [&](const MergeEvent& e) {
            // The absorbed faces' coplanar points pass to the survivor.
            auto absorbed = [&](int f) {
                return f == e.absorbed ||
                       std::find(e.also_absorbed.begin(), e.also_absorbed.end(), f) !=
                           e.also_absorbed.end();
            };
            for (std::size_t p = 0; p < status_.size(); ++p)
                if (status_[p] == PointStatus::Coplanar && absorbed(assigned_[p]))
                    assigned_[p] = e.face;
            remove_face(e.absorbed);
            for (int f : e.also_absorbed) remove_face(f);
            create(e.face, e.polygon);
            for (int v : e.removed_vertices) {
                status_[v] = PointStatus::Interior;
                for (std::size_t f = 0; f < polygons_.size(); ++f) {
                    if (!live_[f]) continue;
                    auto& poly = polygons_[f];
                    poly.erase(std::remove(poly.begin(), poly.end(), v), poly.end());
                }
            }
        },
        [](const InvertedFaceEvent&) {},
        [&](const PointsReassignedEvent& e) {
            for (std::size_t i = 0; i < e.points.size(); ++i) {
                status_[e.points[i]] = PointStatus::Assigned;
                assigned_[e.points[i]] = e.faces[i];
            }
        },
        [&](const PointsDiscardedEvent& e) {
            for (int p : e.points) {
                status_[p] = PointStatus::Interior;
                assigned_[p] = -1;
            }
        },
        [&](const PointsCoplanarEvent& e) {
            for (std::size_t i = 0; i < e.points.size(); ++i) {
                status_[e.points[i]] = PointStatus::Coplanar;
                assigned_[e.points[i]] = e.faces[i];
            }
        },
        [&](const DoneEvent&) { done_ = true; },
    }, event);
}

}  // namespace hullscope
