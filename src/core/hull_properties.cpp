// The seed's properties of a convex hull, checked on the hull alone (hull_properties.hpp).

#include "hullscope/hull_properties.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <utility>

#include "hullscope/text.hpp"

namespace hullscope {

namespace {

std::string num(double v) { return number_text(v, 4); }

// SplitMix64: the same rays on every machine.
struct Random {
    std::uint64_t state;
    std::uint64_t next() {
        std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
        return z ^ (z >> 31);
    }
    double unit() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }  // [0, 1)
    Vec3 direction() {  // uniform on the sphere
        const double z = 2 * unit() - 1, phi = 2 * M_PI * unit(), r = std::sqrt(std::max(0.0, 1 - z * z));
        return {r * std::cos(phi), r * std::sin(phi), z};
    }
};

class Checker {
public:
    Checker(const Hull& hull, const PropertyOptions& options) : h_(hull), o_(options) {
        limit_ = o_.limit >= 0 ? o_.limit : 4 * hull.tolerance;
        for (const Vec3& p : h_.positions) centroid_ += p;
        if (!h_.positions.empty()) centroid_ = centroid_ * (1.0 / static_cast<double>(h_.positions.size()));
        for (const Vec3& p : h_.positions) radius_ = std::max(radius_, length(p - centroid_));
        face_centroids();
    }

    PropertyReport run() {
        const bool closed_ok = closed();
        behind();
        report_.flat = h_.faces.size() == 2 &&
                       dot(h_.faces[0].plane.normal, h_.faces[1].plane.normal) < -1 + 1e-12;
        if (report_.flat) return std::move(report_);
        outward();
        if (closed_ok) apart(), rays();
        return std::move(report_);
    }

private:
    bool full() const { return report_.findings.size() >= o_.max_findings; }
    void found(const char* property, std::string detail, int face = -1, int vertex = -1, double distance = 0) {
        if (!full()) report_.findings.push_back({property, std::move(detail), face, vertex, distance});
    }
    Vec3 at(int v) const { return h_.positions[static_cast<std::size_t>(v)]; }
    std::string edge_name(const HullEdge& e) const {
        const int head = h_.edges[static_cast<std::size_t>(e.next)].vert;
        return std::to_string(e.vert) + " -> " + std::to_string(head);
    }

    void face_centroids() {
        for (const HullFace& f : h_.faces) {
            Vec3 c;
            for (int v : f.vertices) c += at(v);
            centres_.push_back(f.vertices.empty() ? c : c * (1.0 / static_cast<double>(f.vertices.size())));
        }
    }

    bool closed() {
        const std::size_t before = report_.findings.size();
        const int n = static_cast<int>(h_.edges.size());
        for (std::size_t f = 0; f < h_.faces.size(); ++f)
            if (h_.faces[f].vertices.size() < 3)
                found("closed", "face " + std::to_string(f) + " has " + std::to_string(h_.faces[f].vertices.size()) +
                                    " vertices", static_cast<int>(f));
        for (int i = 0; i < n && !full(); ++i) {
            const HullEdge& e = h_.edges[static_cast<std::size_t>(i)];
            const bool next_ok = e.next >= 0 && e.next < n && h_.edges[static_cast<std::size_t>(e.next)].face == e.face;
            if (!next_ok) {
                found("closed", "half-edge " + std::to_string(i) + " of face " + std::to_string(e.face) +
                                    " has no next half-edge in its face", e.face);
                continue;
            }
            const bool twin_ok = e.twin >= 0 && e.twin < n && h_.edges[static_cast<std::size_t>(e.twin)].twin == i &&
                                 h_.edges[static_cast<std::size_t>(e.twin)].face != e.face &&
                                 h_.edges[static_cast<std::size_t>(e.twin)].vert == h_.edges[static_cast<std::size_t>(e.next)].vert;
            if (!twin_ok)
                found("closed", "the edge " + edge_name(e) + " of face " + std::to_string(e.face) +
                                    " has no edge running back in another face: the hull is not closed", e.face, e.vert);
        }
        if (report_.findings.size() == before) {
            const long v = static_cast<long>(h_.positions.size()), e = n / 2, f = static_cast<long>(h_.faces.size());
            if (v - e + f != 2)
                found("closed", "V - E + F = " + std::to_string(v) + " - " + std::to_string(e) + " + " + std::to_string(f) +
                                    " = " + std::to_string(v - e + f) + ", not 2");
        }
        return report_.findings.size() == before;
    }

    // Every vertex against every plane; the worst offender a face.
    void behind() {
        for (std::size_t f = 0; f < h_.faces.size() && !full(); ++f) {
            double worst = limit_;
            int worst_v = -1;
            for (std::size_t v = 0; v < h_.positions.size(); ++v)
                if (const double d = h_.faces[f].plane.distance(h_.positions[v]); d > worst) worst = d, worst_v = static_cast<int>(v);
            if (worst_v >= 0)
                found("behind", "vertex " + std::to_string(worst_v) + " is " + num(worst) + " above the plane of face " +
                                    std::to_string(f) + " (limit " + num(limit_) + ")",
                      static_cast<int>(f), worst_v, worst);
        }
    }

    void outward() {
        for (std::size_t f = 0; f < h_.faces.size() && !full(); ++f) {
            const double d = dot(h_.faces[f].plane.normal, centres_[f] - centroid_);
            if (!(d > 0))
                found("outward", "the normal of face " + std::to_string(f) + " points " +
                                     (d < 0 ? "towards" : "across") + " the centre of mass (" + num(d) + ")",
                      static_cast<int>(f), -1, d);
        }
    }

    void apart() {
        for (std::size_t i = 0; i < h_.edges.size() && !full(); ++i) {
            const HullEdge& e = h_.edges[i];
            const HullEdge& t = h_.edges[static_cast<std::size_t>(e.twin)];
            if (e.face > t.face) continue;  // each edge once
            const auto f = static_cast<std::size_t>(e.face), g = static_cast<std::size_t>(t.face);
            const double apart = dot(h_.faces[f].plane.normal - h_.faces[g].plane.normal, centres_[f] - centres_[g]);
            if (!(apart > 0))
                found("apart", "across the edge " + edge_name(e) + " the normals of faces " + std::to_string(f) + " and " +
                                   std::to_string(g) + " do not point away from each other (" + num(apart) +
                                   (apart == 0 ? ": the faces are coplanar)" : ": the edge is concave)"),
                      e.face, e.vert, apart);
        }
    }

    // Rays from far outside through a random point inside (between the centroid and a vertex):
    // each must cross the surface twice, going in and then coming out.
    void rays() {
        if (h_.positions.empty()) return;
        Random random{o_.seed};
        const double same = 1e-9 * std::max(radius_, 1e-300);  // hits this close are one (an edge, a vertex)
        for (std::size_t r = 0; r < o_.rays && !full(); ++r) {
            ++report_.rays;
            const Vec3 vertex = h_.positions[static_cast<std::size_t>(random.next() % h_.positions.size())];
            const Vec3 target = centroid_ + (vertex - centroid_) * (0.9 * random.unit());
            const Vec3 d = random.direction();
            const Vec3 origin = target - d * (3 * radius_ + 1e-300);
            struct Hit {
                double t;
                double along;  // normal . direction: < 0 going in
            };
            std::vector<Hit> hits;
            for (std::size_t f = 0; f < h_.faces.size(); ++f) {
                const HullFace& face = h_.faces[f];
                const double along = dot(face.plane.normal, d);
                if (along == 0) continue;
                const double t = -face.plane.distance(origin) / along;
                if (inside_polygon(face, origin + d * t)) hits.push_back({t, along});
            }
            std::sort(hits.begin(), hits.end(), [](const Hit& a, const Hit& b) { return a.t < b.t; });
            std::vector<Hit> distinct;
            for (const Hit& x : hits)
                if (distinct.empty() || x.t - distinct.back().t > same) distinct.push_back(x);
            const bool once = distinct.size() == 2 && distinct[0].along < 0 && distinct[1].along > 0;
            if (!once) {
                char ray[200];
                std::snprintf(ray, sizeof ray, "(%.17g, %.17g, %.17g) + t (%.17g, %.17g, %.17g)", origin.x, origin.y,
                              origin.z, d.x, d.y, d.z);
                found("rays", "the ray " + std::string(ray) + " crosses the surface " + std::to_string(distinct.size()) +
                                  " times, not once in and once out");
            }
        }
    }

    // q on the inner side of every edge, within the slack the hits are merged by. An edge
    // shorter than that slack (two vertices a few ulps apart, which the builder keeps when
    // they are more than its tolerance apart) has no direction to be inside of: its half-plane
    // through rounding noise cut a quarter off a face, and rays went in and never came out.
    // The edges either side of it bound the face there to within the slack. A face with no
    // edge longer than the slack is a point: q must be within the slack of its first corner.
    bool inside_polygon(const HullFace& face, Vec3 q) const {
        const std::size_t m = face.vertices.size();
        const double slack = 1e-9 * radius_;
        bool bounded = false;
        for (std::size_t i = 0; i < m; ++i) {
            const Vec3 a = at(face.vertices[i]), b = at(face.vertices[(i + 1) % m]);
            const Vec3 ab = b - a;
            const double ab_length = length(ab);
            if (ab_length <= slack) continue;
            bounded = true;
            if (dot(cross(ab, q - a), face.plane.normal) < -slack * ab_length) return false;
        }
        return bounded || (m > 0 && length(q - at(face.vertices[0])) <= slack);
    }

    const Hull& h_;
    PropertyOptions o_;
    PropertyReport report_;
    double limit_ = 0, radius_ = 0;
    Vec3 centroid_;
    std::vector<Vec3> centres_;
};

}  // namespace

PropertyReport check_hull_properties(const Hull& hull, const PropertyOptions& options) {
    return Checker(hull, options).run();
}

Hull hull_from_polygons(std::vector<Vec3> positions, const std::vector<std::vector<int>>& faces) {
    Hull h;
    h.positions = std::move(positions);
    for (std::size_t v = 0; v < h.positions.size(); ++v) h.vertices.push_back(static_cast<int>(v));
    h.tolerance = derived_tolerance(h.positions);  // what a build of these points would use
    std::map<std::pair<int, int>, int> by_ends;  // directed edge -> half-edge; -1 once used twice
    for (std::size_t f = 0; f < faces.size(); ++f) {
        const std::vector<int>& loop = faces[f];
        HullFace face;
        face.vertices = loop;
        Vec3 newell, mean;
        const std::size_t m = loop.size();
        const int first = static_cast<int>(h.edges.size());
        for (std::size_t i = 0; i < m; ++i) {
            const Vec3 a = h.positions[static_cast<std::size_t>(loop[i])];
            const Vec3 b = h.positions[static_cast<std::size_t>(loop[(i + 1) % m])];
            newell += Vec3{(a.y - b.y) * (a.z + b.z), (a.z - b.z) * (a.x + b.x), (a.x - b.x) * (a.y + b.y)};
            mean += a;
            const int e = static_cast<int>(h.edges.size());
            h.edges.push_back({loop[i], first + static_cast<int>((i + 1) % m), -1, static_cast<int>(f)});
            const auto [it, fresh] = by_ends.emplace(std::pair{loop[i], loop[(i + 1) % m]}, e);
            if (!fresh) it->second = -1;
        }
        const double len = length(newell);
        face.plane.normal = len > 0 ? newell * (1.0 / len) : Vec3{};
        face.plane.offset = m ? dot(face.plane.normal, mean * (1.0 / static_cast<double>(m))) : 0;
        h.faces.push_back(std::move(face));
    }
    for (std::size_t e = 0; e < h.edges.size(); ++e) {
        HullEdge& he = h.edges[e];
        const int head = h.edges[static_cast<std::size_t>(he.next)].vert;
        const auto own = by_ends.find({he.vert, head});
        const auto back = by_ends.find({head, he.vert});
        if (own != by_ends.end() && own->second >= 0 && back != by_ends.end() && back->second >= 0) he.twin = back->second;
    }
    return h;
}

}  // namespace hullscope
