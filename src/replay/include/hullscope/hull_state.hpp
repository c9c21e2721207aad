// The hull's state rebuilt from the event stream by applying its mutations in order
// (apply_mutations), kept whole at each step: the plain reference the replay engine's indexed
// state is tested against, and what `hullscope check` judges.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "hullscope/events.hpp"

namespace hullscope {

class HullState {
public:
    explicit HullState(std::size_t point_count);

    void apply(const Event& event);

    // Face ids are those of the events; a face is live from its creation to its deletion.
    std::size_t face_capacity() const { return polygons_.size(); }
    bool face_live(int face) const;
    const std::vector<int>& polygon(int face) const { return polygons_[face]; }
    const Plane& plane(int face) const { return planes_[face]; }
    std::vector<int> live_faces() const;
    // Input indices of the points that are hull vertices now, ascending.
    std::vector<int> vertices() const;

    std::size_t point_count() const { return status_.size(); }
    PointStatus status(int point) const { return status_[point]; }
    int assigned_face(int point) const { return assigned_[point]; }  // Assigned, Coplanar or Outside
    // Points added by the stream (PointsAddedEvent), by id: empty for an input point.
    const std::vector<Vec3>& added_positions() const { return added_; }
    bool done() const { return done_; }

    // The sink apply_mutations calls (mutations.hpp); out-of-range ids are ignored.
    void create_face(int face, std::span<const int> polygon, const Plane& plane);
    void change_face(int face, std::span<const int> polygon, const Plane& plane);
    void delete_face(int face);
    void hand_over(int from, int to);
    void move_point(int point, PointStatus status, int face);
    void add_point(int point, Vec3 position);
    void remove_point(int point);

private:
    bool point_ok(int p) const { return p >= 0 && static_cast<std::size_t>(p) < status_.size(); }
    std::vector<std::vector<int>> polygons_;
    std::vector<Plane> planes_;
    std::vector<char> live_;
    std::vector<PointStatus> status_;
    std::vector<int> assigned_;
    std::vector<Vec3> added_;  // by point id (input points: unused)
    std::vector<std::vector<int>> coplanar_of_;  // by face: points made coplanar with it (some moved on since)
    bool done_ = false;
};

}  // namespace hullscope
