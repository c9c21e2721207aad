#include "query_tool.hpp"

#include <algorithm>
#include <cmath>

#include "hullscope/text.hpp"

namespace hullscope::ui {

namespace {

constexpr Rgba kQuery{90, 220, 255, 255};   // the point or the ray
constexpr Rgba kEnter{120, 255, 140, 255};
constexpr Rgba kExit{255, 120, 200, 255};

std::string vec_text(Vec3 v) {
    std::string s = "(";
    for (double c : {v.x, v.y, v.z}) s.append(s.size() > 1 ? ", " : "").append(number_text(c, 6));
    return s.append(")");
}

}  // namespace

QueryAnswer answer_query(const Replay::State& state, const QueryInput& input, double tolerance, double reach) {
    QueryAnswer a;
    const std::vector<ReplayFace> faces = state.faces();
    if (state.dimension() != 3 || faces.size() < 4) {
        a.lines.push_back("nothing to ask yet: the hull at this step has no 3-D faces");
        return a;
    }
    a.asked = true;
    std::vector<Plane> planes;
    planes.reserve(faces.size());
    for (const ReplayFace& f : faces) planes.push_back(f.plane);
    auto id = [&](int index) { return index < 0 ? -1 : faces[static_cast<std::size_t>(index)].id; };
    if (!input.ray) {
        a.point = query_point(planes, input.point, tolerance);
        for (std::size_t i = 0; i < faces.size(); ++i)
            a.planes.push_back({faces[i].id, planes[i].distance(input.point), false});
        std::sort(a.planes.begin(), a.planes.end(), [](const PlaneReading& x, const PlaneReading& y) { return x.value > y.value; });
        a.point.face = id(a.point.face);
        a.lines.push_back("the point " + vec_text(input.point) + " is " + point_side_name(a.point.side));
        a.lines.push_back((a.point.distance > 0 ? "above face " : "below face ") + std::to_string(a.point.face) + " by " +
                          number_text(std::fabs(a.point.distance), 6) + ", the plane it is farthest above");
        a.marks.points.push_back({input.point, std::string("query: ") + point_side_name(a.point.side), kQuery});
        a.marks.legend.push_back({LegendEntry::Mark::Ring, kQuery, std::string("query point: ") + point_side_name(a.point.side)});
        return a;
    }
    a.ray = query_ray(planes, input.origin, input.direction);
    for (std::size_t i = 0; i < faces.size(); ++i) {
        const double along = dot(planes[i].normal, input.direction);
        if (along == 0) continue;
        a.planes.push_back({faces[i].id, -planes[i].distance(input.origin) / along, along < 0});
    }
    std::sort(a.planes.begin(), a.planes.end(), [](const PlaneReading& x, const PlaneReading& y) { return x.value < y.value; });
    a.ray.enter_face = id(a.ray.enter_face);
    a.ray.exit_face = id(a.ray.exit_face);
    const double len = length(input.direction);
    if (!a.ray.hit) {
        a.lines.push_back("the ray misses the hull");
        a.marks.lines.push_back({input.origin, input.origin + input.direction * (len > 0 ? reach / len : 0.0), kQuery});
        a.marks.legend.push_back({LegendEntry::Mark::Line, kQuery, "query ray: a miss"});
        return a;
    }
    const Vec3 in = input.origin + input.direction * a.ray.enter, out = input.origin + input.direction * a.ray.exit;
    a.lines.push_back(a.ray.enter_face < 0 ? "the ray starts inside the hull"
                                           : "enters at t = " + number_text(a.ray.enter, 6) + " through face " +
                                                 std::to_string(a.ray.enter_face) + ", at " + vec_text(in));
    a.lines.push_back("leaves at t = " + number_text(a.ray.exit, 6) + " through face " + std::to_string(a.ray.exit_face) +
                      ", at " + vec_text(out));
    a.marks.lines.push_back({input.origin, out + (out - input.origin) * 0.25, kQuery});
    if (a.ray.enter_face >= 0) a.marks.points.push_back({in, "in, f" + std::to_string(a.ray.enter_face), kEnter});
    a.marks.points.push_back({out, "out, f" + std::to_string(a.ray.exit_face), kExit});
    a.marks.legend.push_back({LegendEntry::Mark::Line, kQuery, "query ray"});
    a.marks.legend.push_back({LegendEntry::Mark::Ring, kEnter, "where it enters"});
    a.marks.legend.push_back({LegendEntry::Mark::Ring, kExit, "where it leaves"});
    return a;
}

}  // namespace hullscope::ui
