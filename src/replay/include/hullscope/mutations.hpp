// What a stream's mutations do, said once for every consumer that rebuilds a hull from them
// (the replay engine, HullState, `hullscope check`): each mutation event turned into calls on a
// sink, in order. Structure and decision events change nothing here.
//
// A sink has:
//   void create_face(int face, std::span<const int> polygon, const Plane& plane);
//   void change_face(int face, std::span<const int> polygon, const Plane& plane);
//   void delete_face(int face);
//   void hand_over(int from, int to);  // from's coplanar points are to's (before from's deletion)
//   void move_point(int point, PointStatus status, int face);  // face -1 but for assigned, coplanar
//   void add_point(int point, Vec3 position);
//   void remove_point(int point);
#pragma once

#include <span>

#include "hullscope/event_fields.hpp"
#include "hullscope/events.hpp"

namespace hullscope {

// The plane of a face an event gives none for; a sink may keep a reference to it (as to the
// event's own planes).
inline constexpr Plane kNoPlane{};

template <class Sink> void apply_mutations(const Event& event, Sink& sink) {
    // Each face's polygon and plane (their shapes checked by whoever read the stream; a face
    // whose polygon does not fit is skipped).
    auto each_polygon = [](const auto& e, auto&& fn) {
        for_each_polygon(e, [&](std::size_t i, std::span<const int> polygon) {
            if (i < e.faces.size() && !polygon.empty()) fn(e.faces[i], polygon, i < e.planes.size() ? e.planes[i] : kNoPlane);
        });
    };
    std::visit(Overloaded{
                   [&](const FacesCreatedEvent& e) {
                       each_polygon(e, [&](int f, std::span<const int> p, const Plane& pl) { sink.create_face(f, p, pl); });
                   },
                   [&](const FacesChangedEvent& e) {
                       each_polygon(e, [&](int f, std::span<const int> p, const Plane& pl) { sink.change_face(f, p, pl); });
                   },
                   [&](const FacesDeletedEvent& e) {
                       for (int f : e.faces) {
                           if (e.into >= 0 && f != e.into) sink.hand_over(f, e.into);
                           sink.delete_face(f);
                       }
                   },
                   [&](const PointsMovedEvent& e) {
                       const bool with_face = status_names_face(e.status);
                       for (std::size_t i = 0; i < e.points.size(); ++i)
                           sink.move_point(e.points[i], e.status, with_face && i < e.faces.size() ? e.faces[i] : -1);
                   },
                   [&](const PointsAddedEvent& e) {
                       for (std::size_t i = 0; i < e.points.size() && i < e.positions.size(); ++i)
                           sink.add_point(e.points[i], e.positions[i]);
                   },
                   [&](const PointsRemovedEvent& e) {
                       for (int p : e.points) sink.remove_point(p);
                   },
                   [](const auto&) {},
               },
               event);
}

}  // namespace hullscope
