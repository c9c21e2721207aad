#include "hullscope/hull_state.hpp"

#include "hullscope/mutations.hpp"

namespace hullscope {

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

void HullState::create_face(int face, std::span<const int> polygon, const Plane& plane) {
    if (face < 0) return;
    if (face >= static_cast<int>(polygons_.size())) {
        polygons_.resize(face + 1);
        planes_.resize(face + 1);
        live_.resize(face + 1, 0);
    }
    polygons_[face].assign(polygon.begin(), polygon.end());
    planes_[face] = plane;
    live_[face] = 1;
}

void HullState::change_face(int face, std::span<const int> polygon, const Plane& plane) {
    if (face_live(face)) create_face(face, polygon, plane);
}

void HullState::delete_face(int face) {
    if (!face_live(face)) return;
    live_[face] = 0;
    polygons_[face].clear();
}

void HullState::move_point(int point, PointStatus status, int face) {
    if (!point_ok(point)) return;
    status_[point] = status;
    assigned_[point] = face;
    if (status == PointStatus::Coplanar && face >= 0) {
        if (static_cast<std::size_t>(face) >= coplanar_of_.size()) coplanar_of_.resize(static_cast<std::size_t>(face) + 1);
        coplanar_of_[static_cast<std::size_t>(face)].push_back(point);
    }
}

// The list of `from` may hold points that have moved on since: only those still coplanar with
// it go.
void HullState::hand_over(int from, int to) {
    if (from < 0 || to < 0 || static_cast<std::size_t>(from) >= coplanar_of_.size()) return;
    std::vector<int> points = std::move(coplanar_of_[static_cast<std::size_t>(from)]);
    coplanar_of_[static_cast<std::size_t>(from)] = {};
    for (int p : points)
        if (status_[p] == PointStatus::Coplanar && assigned_[p] == from) move_point(p, PointStatus::Coplanar, to);
}

void HullState::add_point(int point, Vec3 position) {
    if (point != static_cast<int>(status_.size())) return;  // ids are the next free indices
    status_.push_back(PointStatus::Unprocessed);
    assigned_.push_back(-1);
    added_.resize(status_.size());
    added_.back() = position;
}

void HullState::remove_point(int point) { move_point(point, PointStatus::Removed, -1); }

void HullState::apply(const Event& event) {
    apply_mutations(event, *this);
    if (std::holds_alternative<DoneEvent>(event)) done_ = true;
}

}  // namespace hullscope
