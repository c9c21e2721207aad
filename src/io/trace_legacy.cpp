// Traces of formats 1 and 2: their events decoded as they were written, then said again in the
// format-3 vocabulary (converted on reading). The old stream left its effects implicit (a merge
// dropped its removed vertices "from every polygon"; the absorbed faces' coplanar points passed
// to the survivor unsaid; no planes): Converter keeps the polygons and the coplanar lists to
// name them, and gives every face the plane predicted_plane computes for its polygon (the
// 3-D builder's own for triangles; Newell's for merged polygons, within rounding of the
// builder's).
#include "trace_legacy.hpp"

#include <algorithm>
#include <limits>
#include <string>
#include <vector>

#include "event_codec.hpp"

namespace hullscope::legacy {

namespace {

using trace_bytes::In;

// ---- the old events, as formats 1 and 2 held them ------------------------------------------

struct OldDimension {
    int dimension = 3, input_dimension = 3;
    Fallback fallback = Fallback::None;
    std::span<const int> points;
    double pair_distance = 0, line_distance = 0, plane_distance = 0, tolerance = 0;
    int dropped_axis = -1;
    Vec3 normal{};
};
struct OldSimplex {
    std::span<const int> points;
    double pair_distance = 0, line_distance = 0, plane_distance = 0;
    std::span<const int> faces, face_vertices;
    double tolerance = 0;
};
struct OldExtreme {
    int iteration = 0, face = -1, point = -1;
    double distance = 0;
};
struct OldVisible {
    int iteration = 0;
    std::span<const int> faces;
    std::span<const double> distances;
};
struct OldHorizon {
    int iteration = 0;
    std::span<const HorizonEdge> edges;
};
struct OldNewFaces {
    int iteration = 0, apex = -1;
    std::span<const int> faces, face_vertices, deleted_faces, removed_vertices;
};
struct OldMerge {
    int iteration = 0, face = -1, absorbed = -1;
    MergeReason reason = MergeReason::Coplanar;
    double distance = 0, tolerance = 0;
    std::span<const int> also_absorbed, polygon, removed_vertices;
};
struct OldInverted {
    int iteration = 0, face = -1;
    double reference_distance = 0, area = 0;
    int neighbor = -1;
};
struct OldReassigned {
    int iteration = 0;
    std::span<const int> points, faces;
};
struct OldCoplanar {
    int iteration = 0;
    std::span<const int> points, faces;
};
struct OldDiscarded {
    int iteration = 0;
    std::span<const int> points;
};

// ---- the old events said in the new vocabulary ---------------------------------------------

class Converter {
public:
    Converter(std::span<const Vec3> points, EventLog& log)
        : points_(points), log_(log), faces_of_(points.size()) {}

    void convert(const OldDimension& e) {
        dropped_axis_ = e.dropped_axis;
        stage(StageKind::Setup, 0);
        SimplexSearchEvent s;
        s.points = e.points, s.pair_distance = e.pair_distance, s.line_distance = e.line_distance;
        s.plane_distance = e.plane_distance, s.tolerance = e.tolerance;
        log_.on_event(s);
        DimensionEvent d;
        d.dimension = e.dimension, d.input_dimension = e.input_dimension, d.fallback = e.fallback;
        d.tolerance = e.tolerance, d.dropped_axis = e.dropped_axis, d.normal = e.normal;
        log_.on_event(d);
        // The fallbacks without faces: the hull is the end points, or the one point.
        const std::size_t ends = e.fallback == Fallback::Segment ? 2 : e.fallback == Fallback::Point ? 1 : 0;
        if (ends > 0) moved(PointStatus::Vertex, e.points.first(std::min(ends, e.points.size())), {});
    }
    void convert(const OldSimplex& e) {
        created(e.faces, e.face_vertices);
        moved(PointStatus::Vertex, e.points, {});
    }
    void convert(const OldExtreme& e) {
        stage(StageKind::Iteration, e.iteration);
        ExtremePointEvent x;
        x.face = e.face, x.point = e.point, x.distance = e.distance;
        log_.on_event(x);
    }
    void convert(const OldVisible& e) {
        VisibleFacesEvent x;
        x.faces = e.faces, x.distances = e.distances;
        log_.on_event(x);
    }
    void convert(const OldHorizon& e) {
        HorizonEvent x;
        x.edges = e.edges;
        log_.on_event(x);
    }
    void convert(const OldNewFaces& e) {
        deleted(e.deleted_faces);
        created(e.faces, e.face_vertices);
        const int apex[1] = {e.apex};
        moved(PointStatus::Vertex, apex, {});
        if (!e.removed_vertices.empty()) moved(PointStatus::Interior, e.removed_vertices, {});
    }
    void convert(const OldMerge& e) {
        MergeEvent m;
        m.face = e.face, m.absorbed = e.absorbed, m.also_absorbed = e.also_absorbed, m.reason = e.reason;
        m.rule = e.reason == MergeReason::Inverted ? MergeRule::Repair : MergeRule::Centroid;
        m.distance = e.distance, m.limit = e.tolerance;
        log_.on_event(m);
        std::vector<int> gone{e.absorbed};
        gone.insert(gone.end(), e.also_absorbed.begin(), e.also_absorbed.end());
        deleted(gone, e.face);  // the absorbed faces' coplanar points pass to the survivor
        // The survivor's new polygon, and every live face that held a removed vertex without it.
        changed_.clear(), changed_sizes_.clear(), changed_vertices_.clear();
        set_polygon(e.face, e.polygon);
        note_change(e.face);
        std::vector<int> holders;
        for (int v : e.removed_vertices)
            if (point_ok(v))
                for (int f : faces_of_[static_cast<std::size_t>(v)])
                    if (f != e.face && std::find(holders.begin(), holders.end(), f) == holders.end()) holders.push_back(f);
        for (int f : holders) {
            std::vector<int> kept;
            for (int x : polygon_[static_cast<std::size_t>(f)])
                if (std::find(e.removed_vertices.begin(), e.removed_vertices.end(), x) == e.removed_vertices.end())
                    kept.push_back(x);
            set_polygon(f, kept);
            note_change(f);
        }
        FacesChangedEvent c;
        c.faces = changed_, c.sizes = changed_sizes_, c.vertices = changed_vertices_, c.planes = changed_planes_;
        log_.on_event(c);
        if (!e.removed_vertices.empty()) moved(PointStatus::Interior, e.removed_vertices, {});
    }
    void convert(const OldInverted& e) {
        InvertedFaceEvent x;
        const double nan = std::numeric_limits<double>::quiet_NaN();
        x.face = e.face, x.reference = {nan, nan, nan}, x.reference_distance = e.reference_distance;
        x.area = e.area, x.neighbor = e.neighbor;
        log_.on_event(x);
    }
    void convert(const OldReassigned& e) { moved(PointStatus::Assigned, e.points, e.faces); }
    void convert(const OldCoplanar& e) { moved(PointStatus::Coplanar, e.points, e.faces); }
    void convert(const OldDiscarded& e) { moved(PointStatus::Interior, e.points, {}); }
    void convert(const DoneEvent& e) {
        stage(StageKind::Finish, e.iterations);
        log_.on_event(e);
    }

private:
    bool point_ok(int p) const { return p >= 0 && static_cast<std::size_t>(p) < points_.size(); }
    bool face_ok(int f) const { return f >= 0 && static_cast<std::size_t>(f) < polygon_.size(); }

    // As the builder tells them: no label (readers name them from kind and number).
    void stage(StageKind kind, int number) {
        StageEvent s;
        s.kind = kind, s.number = number;
        log_.on_event(s);
    }
    void moved(PointStatus status, std::span<const int> points, std::span<const int> faces) {
        PointsMovedEvent m;
        m.status = status, m.points = points, m.faces = faces;
        log_.on_event(m);
    }
    void set_polygon(int f, std::span<const int> polygon) {
        if (f < 0) return;
        if (static_cast<std::size_t>(f) >= polygon_.size()) polygon_.resize(static_cast<std::size_t>(f) + 1);
        auto& current = polygon_[static_cast<std::size_t>(f)];
        for (int v : current)
            if (point_ok(v)) std::erase(faces_of_[static_cast<std::size_t>(v)], f);
        current.assign(polygon.begin(), polygon.end());
        for (int v : current)
            if (point_ok(v)) faces_of_[static_cast<std::size_t>(v)].push_back(f);
    }
    void note_change(int f) {
        if (!face_ok(f)) return;
        const auto& polygon = polygon_[static_cast<std::size_t>(f)];
        changed_.push_back(f);
        changed_sizes_.push_back(static_cast<int>(polygon.size()));
        changed_vertices_.insert(changed_vertices_.end(), polygon.begin(), polygon.end());
        changed_planes_.resize(changed_.size());
        changed_planes_.back() = codec::predicted_plane(points_, polygon, dropped_axis_);
    }
    void created(std::span<const int> faces, std::span<const int> vertices) {
        const std::size_t stride = faces.empty() ? 3 : vertices.size() / faces.size();
        std::vector<int> sizes(faces.size(), static_cast<int>(stride));
        std::vector<Plane> planes(faces.size());
        for (std::size_t i = 0; i < faces.size(); ++i) {
            const auto polygon = vertices.subspan(stride * i, stride);
            set_polygon(faces[i], polygon);
            planes[i] = codec::predicted_plane(points_, polygon, dropped_axis_);
        }
        FacesCreatedEvent c;
        c.faces = faces, c.sizes = sizes, c.vertices = vertices, c.planes = planes;
        log_.on_event(c);
    }
    void deleted(std::span<const int> faces, int into = -1) {
        for (int f : faces) set_polygon(f, {});
        FacesDeletedEvent d;
        d.faces = faces;
        d.into = into;
        log_.on_event(d);
    }

    std::span<const Vec3> points_;
    EventLog& log_;
    int dropped_axis_ = -1;
    std::vector<std::vector<int>> polygon_;      // by face id, as last set (empty: not live)
    std::vector<std::vector<int>> faces_of_;     // by point: the faces whose polygon holds it
    std::vector<int> changed_, changed_sizes_, changed_vertices_;
    std::vector<Plane> changed_planes_;
};

// ---- reading the old bytes -----------------------------------------------------------------

// Checks the indices of each event against the points and the faces created so far.
class Checker {
public:
    Checker(In& in, std::size_t points) : in_(in), points_(points) {}

    void point(int p, std::size_t at, const char* what, bool allow_none = false) const {
        if (allow_none && p == -1) return;
        if (p < 0 || static_cast<std::size_t>(p) >= points_)
            in_.fail(at, in_.where + what + " " + std::to_string(p) + " is not a point index (the trace has " +
                             std::to_string(points_) + " points)");
    }
    void points(std::span<const int> ps, std::size_t at, const char* what, bool allow_none = false) const {
        for (int p : ps) point(p, at, what, allow_none);
    }
    void face(int f, std::size_t at, const char* what, bool allow_none = false) const {
        if (allow_none && f == -1) return;
        if (f < 0 || static_cast<std::uint64_t>(f) >= bound_)
            in_.fail(at, in_.where + what + " " + std::to_string(f) + " was never created (" +
                             std::to_string(bound_) + " face ids so far)");
    }
    void faces(std::span<const int> fs, std::size_t at, const char* what) const {
        for (int f : fs) face(f, at, what);
    }
    // New faces: ids below the number of faces created so far (this event's included).
    void create(std::span<const int> fs, std::size_t at, const char* what) {
        created_ += fs.size();
        for (int f : fs) {
            if (f < 0 || static_cast<std::uint64_t>(f) >= created_)
                in_.fail(at, in_.where + what + " " + std::to_string(f) + " is out of range (" +
                                 std::to_string(created_) + " faces created)");
            bound_ = std::max<std::uint64_t>(bound_, static_cast<std::uint64_t>(f) + 1);
        }
    }
    void stride(std::size_t faces, std::size_t vertices, std::size_t at) const {
        if (faces == 0 ? vertices == 0 : vertices == 2 * faces || vertices == 3 * faces) return;
        in_.fail(at, in_.where + "face_vertices has " + std::to_string(vertices) + " entries for " +
                         std::to_string(faces) + " faces (2 or 3 a face)");
    }
    void same(std::size_t a, std::size_t b, std::size_t at, const char* what) const {
        if (a != b)
            in_.fail(at, in_.where + what + ": " + std::to_string(a) + " against " + std::to_string(b));
    }
    void iteration(int it, std::size_t at) const {
        if (it < 0) in_.fail(at, in_.where + "iteration " + std::to_string(it) + " is negative");
    }

private:
    In& in_;
    std::size_t points_;
    std::uint64_t created_ = 0;
    std::uint64_t bound_ = 0;
};

// An event's arrays as they are read, kept from one event to the next for their capacity
// (the log copies them): allocating them afresh for each of a big trace's millions of events
// was a fifth of its decoding.
struct DecodeScratch {
    std::vector<int> a, b, c, d;
    std::vector<double> ds;
    std::vector<HorizonEdge> edges;
};

void decode_event(In& in, Checker& check, Converter& log, std::uint32_t format_version, DecodeScratch& scratch) {
    const std::size_t start = in.pos();
    const std::uint8_t type = in.u8("event type");
    auto& [a, b, c, d, ds, edges] = scratch;
    switch (type) {
        case 0: {
            in.where += "(dimension): ";
            OldDimension e;
            e.dimension = in.i32("dimension");
            e.input_dimension = in.i32("input_dimension");
            const std::uint8_t fb = in.u8("fallback");
            if (e.dimension < 0 || e.dimension > 3 || (e.input_dimension != 2 && e.input_dimension != 3) || fb > 3)
                in.fail(start, in.where + "dimension " + std::to_string(e.dimension) + ", input_dimension " +
                                   std::to_string(e.input_dimension) + " or fallback " + std::to_string(fb) +
                                   " out of range");
            e.fallback = static_cast<Fallback>(fb);
            const std::size_t at = in.pos();
            in.ints(a, "points");
            check.points(a, at, "point", true);
            e.points = a;
            e.pair_distance = in.f64("pair_distance");
            e.line_distance = in.f64("line_distance");
            e.plane_distance = in.f64("plane_distance");
            e.tolerance = in.f64("tolerance");
            const std::size_t axis_at = in.pos();
            e.dropped_axis = in.i32("dropped_axis");
            if (e.dropped_axis < -1 || e.dropped_axis > 2)
                in.fail(axis_at, in.where + "dropped_axis " + std::to_string(e.dropped_axis) + " out of range");
            e.normal.x = in.f64("normal");
            e.normal.y = in.f64("normal");
            e.normal.z = in.f64("normal");
            log.convert(e);
            return;
        }
        case 1: {
            in.where += "(initial_simplex): ";
            OldSimplex e;
            std::size_t at = in.pos();
            in.ints(a, "points");
            check.points(a, at, "point");
            e.points = a;
            e.pair_distance = in.f64("pair_distance");
            e.line_distance = in.f64("line_distance");
            e.plane_distance = in.f64("plane_distance");
            at = in.pos();
            in.ints(b, "faces");
            check.create(b, at, "face");
            e.faces = b;
            at = in.pos();
            in.ints(c, "face_vertices");
            check.stride(b.size(), c.size(), at);
            check.points(c, at, "face vertex");
            e.face_vertices = c;
            e.tolerance = in.f64("tolerance");
            log.convert(e);
            return;
        }
        case 2: {
            in.where += "(extreme_point): ";
            OldExtreme e;
            const std::size_t at = in.pos();
            e.iteration = in.i32("iteration");
            e.face = in.i32("face");
            e.point = in.i32("point");
            e.distance = in.f64("distance");
            check.iteration(e.iteration, at);
            check.face(e.face, at, "face");
            check.point(e.point, at, "point");
            log.convert(e);
            return;
        }
        case 3: {
            in.where += "(visible_faces): ";
            OldVisible e;
            std::size_t at = in.pos();
            e.iteration = in.i32("iteration");
            check.iteration(e.iteration, at);
            at = in.pos();
            in.ints(a, "faces");
            check.faces(a, at, "face");
            at = in.pos();
            in.doubles(ds, "distances");
            check.same(a.size(), ds.size(), at, "distances do not match the faces");
            e.faces = a;
            e.distances = ds;
            log.convert(e);
            return;
        }
        case 4: {
            in.where += "(horizon): ";
            OldHorizon e;
            const std::size_t at = in.pos();
            e.iteration = in.i32("iteration");
            check.iteration(e.iteration, at);
            // An edge takes at least 4 varint bytes, and 8 more for its distance in format 2.
            const std::size_t n = in.count(format_version >= 2 ? 12 : 4, "edges");
            edges.assign(n, HorizonEdge{});
            HorizonEdge prev{0, 0, 0, 0};
            for (HorizonEdge& h : edges) {
                const std::size_t eat = in.pos();
                h.tail = in.delta(prev.tail, "tail");
                h.head = in.delta(prev.head, "head");
                h.inside = in.delta(prev.inside, "inside");
                h.outside = in.delta(prev.outside, "outside");
                if (format_version >= 2) h.outside_distance = in.f64("outside distance");
                prev = h;
                check.point(h.tail, eat, "tail");
                check.point(h.head, eat, "head");
                check.face(h.inside, eat, "inside face");
                check.face(h.outside, eat, "outside face");
            }
            e.edges = edges;
            log.convert(e);
            return;
        }
        case 5: {
            in.where += "(new_faces): ";
            OldNewFaces e;
            std::size_t at = in.pos();
            e.iteration = in.i32("iteration");
            e.apex = in.i32("apex");
            check.iteration(e.iteration, at);
            check.point(e.apex, at, "apex");
            const std::size_t faces_at = in.pos();
            in.ints(a, "faces");
            at = in.pos();
            in.ints(b, "face_vertices");
            check.stride(a.size(), b.size(), at);
            check.points(b, at, "face vertex");
            at = in.pos();
            in.ints(c, "deleted_faces");
            check.faces(c, at, "deleted face");
            at = in.pos();
            in.ints(d, "removed_vertices");
            check.points(d, at, "removed vertex");
            check.create(a, faces_at, "face");
            e.faces = a;
            e.face_vertices = b;
            e.deleted_faces = c;
            e.removed_vertices = d;
            log.convert(e);
            return;
        }
        case 6: {
            in.where += "(merge): ";
            OldMerge e;
            std::size_t at = in.pos();
            e.iteration = in.i32("iteration");
            e.face = in.i32("face");
            e.absorbed = in.i32("absorbed");
            check.iteration(e.iteration, at);
            check.face(e.face, at, "face");
            check.face(e.absorbed, at, "absorbed face");
            const std::size_t reason_at = in.pos();
            const std::uint8_t reason = in.u8("reason");
            if (reason > 2) in.fail(reason_at, in.where + "reason " + std::to_string(reason) + " out of range");
            e.reason = static_cast<MergeReason>(reason);
            e.distance = in.f64("distance");
            e.tolerance = in.f64("tolerance");
            at = in.pos();
            in.ints(a, "also_absorbed");
            check.faces(a, at, "also absorbed face");
            at = in.pos();
            in.ints(b, "polygon");
            check.points(b, at, "polygon vertex");
            at = in.pos();
            in.ints(c, "removed_vertices");
            check.points(c, at, "removed vertex");
            e.also_absorbed = a;
            e.polygon = b;
            e.removed_vertices = c;
            log.convert(e);
            return;
        }
        case 7: {
            in.where += "(inverted_face): ";
            OldInverted e;
            const std::size_t at = in.pos();
            e.iteration = in.i32("iteration");
            e.face = in.i32("face");
            e.reference_distance = in.f64("reference_distance");
            e.area = in.f64("area");
            e.neighbor = in.i32("neighbor");
            check.iteration(e.iteration, at);
            check.face(e.face, at, "face");
            check.face(e.neighbor, at, "neighbor", true);
            log.convert(e);
            return;
        }
        case 8:
        case 10: {
            in.where += type == 8 ? "(points_reassigned): " : "(points_coplanar): ";
            std::size_t at = in.pos();
            const int iteration = in.i32("iteration");
            check.iteration(iteration, at);
            at = in.pos();
            in.ints(a, "points");
            check.points(a, at, "point");
            at = in.pos();
            in.ints(b, "faces");
            check.same(a.size(), b.size(), at, "faces do not match the points");
            check.faces(b, at, "face");
            if (type == 8) {
                OldReassigned e;
                e.iteration = iteration;
                e.points = a;
                e.faces = b;
                log.convert(e);
            } else {
                OldCoplanar e;
                e.iteration = iteration;
                e.points = a;
                e.faces = b;
                log.convert(e);
            }
            return;
        }
        case 9: {
            in.where += "(points_discarded): ";
            OldDiscarded e;
            std::size_t at = in.pos();
            e.iteration = in.i32("iteration");
            check.iteration(e.iteration, at);
            at = in.pos();
            in.ints(a, "points");
            check.points(a, at, "point");
            e.points = a;
            log.convert(e);
            return;
        }
        case 11: {
            in.where += "(done): ";
            DoneEvent e;
            e.iterations = in.i32("iterations");
            e.vertices = in.i32("vertices");
            e.faces = in.i32("faces");
            e.edges = in.i32("edges");
            e.merges = in.i32("merges");
            e.inverted_repairs = in.i32("inverted_repairs");
            e.tolerance = in.f64("tolerance");
            log.convert(e);
            return;
        }
        default:
            in.fail(start, in.where + "unknown event type " + std::to_string(type));
    }
}


}  // namespace

void decode_events(In& in, std::uint64_t count, std::uint32_t format_version, std::span<const Vec3> points,
                   EventLog& log) {
    Checker check(in, points.size());
    Converter converter(points, log);
    DecodeScratch scratch;
    for (std::uint64_t i = 0; i < count; ++i) {
        in.where = "event " + std::to_string(i) + " ";
        decode_event(in, check, converter, format_version, scratch);
    }
    in.where.clear();
}

}  // namespace hullscope::legacy
