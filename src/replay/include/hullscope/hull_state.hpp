// The hull's state rebuilt from the event stream alone, by applying events in order.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "hullscope/events.hpp"

namespace hullscope {

// Assigned: in a face's conflict list (outside it). Coplanar: within tolerance of a face's
// plane, on the surface but not a vertex.
enum class PointStatus : std::uint8_t { Unprocessed, Assigned, Coplanar, Interior, Vertex };

class HullState {
public:
    explicit HullState(std::size_t point_count);

    void apply(const Event& event);

    // Face ids are those of the events; a face is live from its creation to its deletion.
    std::size_t face_capacity() const { return polygons_.size(); }
    bool face_live(int face) const;
    const std::vector<int>& polygon(int face) const { return polygons_[face]; }
    std::vector<int> live_faces() const;
    // Input indices of the points that are hull vertices now, ascending.
    std::vector<int> vertices() const;

    PointStatus status(int point) const { return status_[point]; }
    int assigned_face(int point) const { return assigned_[point]; }  // Assigned or Coplanar
    bool done() const { return done_; }

private:
    void create(int face, std::span<const int> polygon);
    void remove_face(int face);
    std::vector<std::vector<int>> polygons_;
    std::vector<char> live_;
    std::vector<PointStatus> status_;
    std::vector<int> assigned_;
    bool done_ = false;
};

}  // namespace hullscope
