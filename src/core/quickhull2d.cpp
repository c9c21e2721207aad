#include "hullscope/quickhull2d.hpp"

#include <algorithm>
#include <cmath>

#include "narration.hpp"
#include "polygon_run.hpp"

namespace hullscope {

namespace {

struct P2 {
    double u = 0, v = 0;
};

double cross2(P2 o, P2 a, P2 b) { return (a.u - o.u) * (b.v - o.v) - (a.v - o.v) * (b.u - o.u); }

// One directed edge of the polygon, counter-clockwise: the inside is on its left.
struct Edge {
    int tail = -1, head = -1;  // input indices
    int prev = -1, next = -1;  // slots
    int id = -1;
    bool live = false, queued = false;
    double nu = 0, nv = 0, offset = 0;  // outward unit normal; n . q - offset is q's distance
    std::vector<int> points;            // outside points
    int farthest = -1;                  // position in points
    double farthest_distance = 0;
};

class Run {
public:
    Run(std::span<const Vec3> points, int dropped_axis, double eps, detail::Narrator& narrate)
        : eps_(eps), dropped_axis_(dropped_axis), narrate_(narrate) {
        const int ua = (dropped_axis + 1) % 3, va = (dropped_axis + 2) % 3;
        pts_.resize(points.size());
        for (std::size_t i = 0; i < points.size(); ++i)
            pts_[i] = {component(points[i], ua), component(points[i], va)};
    }

    Polygon2D build() {
        Polygon2D out;
        const int n = static_cast<int>(pts_.size());
        if (n < 3) return out;
        // The farthest pair of the extremes along u and v: for most inputs those along u, as
        // the lecture has it, but never two points that only happen to share an extreme u.
        int ext[4] = {0, 0, 0, 0};
        for (int i = 1; i < n; ++i) {
            if (pts_[i].u < pts_[ext[0]].u) ext[0] = i;
            if (pts_[i].u > pts_[ext[1]].u) ext[1] = i;
            if (pts_[i].v < pts_[ext[2]].v) ext[2] = i;
            if (pts_[i].v > pts_[ext[3]].v) ext[3] = i;
        }
        int a = ext[0], b = ext[1];
        double best = -1;
        for (int i = 0; i < 4; ++i)
            for (int j = i + 1; j < 4; ++j) {
                const double du = pts_[ext[i]].u - pts_[ext[j]].u, dv = pts_[ext[i]].v - pts_[ext[j]].v;
                if (du * du + dv * dv > best) { best = du * du + dv * dv; a = ext[i]; b = ext[j]; }
            }
        out.pair_distance = std::sqrt(best);
        if (!(out.pair_distance > eps_)) return out;
        int c = -1;
        double area = 0;
        best = -1;
        for (int i = 0; i < n; ++i) {
            const double s = cross2(pts_[a], pts_[b], pts_[i]);
            if (std::fabs(s) > best) { best = std::fabs(s); area = s; c = i; }
        }
        out.line_distance = best / out.pair_distance;
        if (!(out.line_distance > eps_)) return out;
        out.extremes[0] = a; out.extremes[1] = b; out.extremes[2] = c;
        out.ok = true;

        const int tri[3] = {a, area > 0 ? b : c, area > 0 ? c : b};
        int slots[3];
        for (int k = 0; k < 3; ++k) slots[k] = add_edge(tri[k], tri[(k + 1) % 3]);
        for (int k = 0; k < 3; ++k) link(slots[k], slots[(k + 1) % 3]);
        narrate_.simplex_chosen(tri, {out.extremes, out.pair_distance, out.line_distance, 0, eps_}, dropped_axis_);
        orphans_.clear();
        for (int i = 0; i < n; ++i)
            if (i != a && i != b && i != c) orphans_.push_back(i);
        distribute(slots);

        while (!stack_.empty()) {
            const int s = stack_.back();
            stack_.pop_back();
            edges_[s].queued = false;
            if (edges_[s].live && !edges_[s].points.empty()) add_point(s);
        }
        finish(out);
        return out;
    }

private:
    int add_edge(int tail, int head) {
        int s;
        if (!free_.empty()) { s = free_.back(); free_.pop_back(); }
        else { s = static_cast<int>(edges_.size()); edges_.emplace_back(); }
        Edge& e = edges_[s];
        e.tail = tail;
        e.head = head;
        e.id = next_id_++;
        e.live = true;
        e.queued = false;
        e.points.clear();
        e.farthest = -1;
        fit(s);
        ++live_count_;
        return s;
    }

    void fit(int s) {
        Edge& e = edges_[s];
        const P2 t = pts_[e.tail], h = pts_[e.head];
        const double du = h.u - t.u, dv = h.v - t.v, len = std::hypot(du, dv);
        e.nu = dv / len;
        e.nv = -du / len;
        e.offset = e.nu * 0.5 * (t.u + h.u) + e.nv * 0.5 * (t.v + h.v);
    }

    // How far point v stands outside the chord a -> b (positive: to its right, outside).
    double outside_chord(int a, int b, int v) const {
        return -cross2(pts_[a], pts_[b], pts_[v]) /
               std::hypot(pts_[b].u - pts_[a].u, pts_[b].v - pts_[a].v);
    }

    void link(int from, int to) { edges_[from].next = to; edges_[to].prev = from; }

    double distance(int s, int point) const {
        const Edge& e = edges_[s];
        return e.nu * pts_[point].u + e.nv * pts_[point].v - e.offset;
    }

    // The points of a dead edge go to orphans_; the slot is free again.
    void kill(int s) {
        Edge& e = edges_[s];
        orphans_.insert(orphans_.end(), e.points.begin(), e.points.end());
        e.points.clear();
        e.live = false;
        free_.push_back(s);
        --live_count_;
    }

    // Each orphan goes to the candidate edge it is farthest above, is on the boundary within
    // the tolerance (collinear: dropped), or is inside.
    void distribute(std::span<const int> candidates) {
        for (int p : orphans_) {
            double best = -HUGE_VAL;
            int at = -1;
            for (int s : candidates) {
                const double d = distance(s, p);
                if (d > best) { best = d; at = s; }
            }
            if (best > eps_) {
                Edge& e = edges_[at];
                if (e.farthest < 0 || best > e.farthest_distance) {
                    e.farthest = static_cast<int>(e.points.size());
                    e.farthest_distance = best;
                }
                e.points.push_back(p);
                narrate_.point_outside(p, e.id);
                if (!e.queued) { e.queued = true; stack_.push_back(at); }
            } else if (best >= -eps_) {
                narrate_.point_coplanar(p, edges_[at].id);
            } else {
                narrate_.point_inside(p);
            }
        }
        orphans_.clear();
        narrate_.points_sorted();
    }

    // One iteration: the farthest point of edge s becomes a vertex.
    void add_point(int s) {
        ++iteration_;
        Edge& se = edges_[s];
        const int p = se.points[se.farthest];
        const double p_distance = se.farthest_distance;
        se.points[se.farthest] = se.points.back();
        se.points.pop_back();
        se.farthest = -1;  // s sees p, so it is deleted below and its points sorted again
        narrate_.extreme_point_picked(iteration_, se.id, p, p_distance);
        // The visible chain: a convex polygon's edges that see p are contiguous. Walked from s
        // forward, then back; visible_ keeps that order for the event.
        visible_.assign(1, s);
        int first = s, last = s;
        for (int e = edges_[last].next; e != first && distance(e, p) > eps_; e = edges_[e].next) {
            last = e;
            visible_.push_back(e);
        }
        for (int e = edges_[first].prev; e != last && distance(e, p) > eps_; e = edges_[e].prev) {
            first = e;
            visible_.push_back(e);
        }
        const int before = edges_[first].prev, after = edges_[last].next;
        const int h0 = edges_[first].tail, h1 = edges_[last].head;
        if (narrate_.listening()) tell_chain(first, last, p);
        for (int e : visible_) kill(e);
        const int e1 = add_edge(h0, p), e2 = add_edge(p, h1);
        link(before, e1);
        link(e1, e2);
        link(e2, after);
        narrate_.edges_built(p, {edges_[e1].id, edges_[e2].id}, {h0, p, p, h1}, removed_);
        // A vertex beside the cone that stands out of the chord of its two neighbours by no more
        // than the tolerance (or lies inside it: concave) is merged away, repeatedly. d is its
        // distance outside that chord.
        while (live_count_ > 3) {
            const int l = edges_[e1].prev, v = edges_[e1].tail;
            const double d = outside_chord(edges_[l].tail, edges_[e1].head, v);
            if (d > eps_) break;  // a convex vertex stands out of the chord
            edges_[e1].tail = edges_[l].tail;
            fit(e1);
            link(edges_[l].prev, e1);
            merged(e1, l, v, d);
        }
        while (live_count_ > 3) {
            const int r = edges_[e2].next, v = edges_[e2].head;
            const double d = outside_chord(edges_[e2].tail, edges_[r].head, v);
            if (d > eps_) break;
            edges_[e2].head = edges_[r].head;
            fit(e2);
            link(e2, edges_[r].next);
            merged(e2, r, v, d);
        }
        // Orphans can only be outside the new edges or, after a merge moved a line, just
        // beside them.
        int cand[4] = {edges_[e1].prev, e1, e2, edges_[e2].next};
        const int count = cand[3] == cand[0] ? 3 : 4;
        distribute(std::span<const int>(cand, count));
    }

    // What the narrator is told of the visible chain first..last, seen from p: the edges, p's
    // distance above each, the vertices inside the chain, and its two ends. Before the chain's
    // slots are reused, which changes their lines.
    void tell_chain(int first, int last, int p) {
        chain_ids_.clear(); chain_distances_.clear(); removed_.clear();
        for (int e : visible_) { chain_ids_.push_back(edges_[e].id); chain_distances_.push_back(distance(e, p)); }
        for (int e = first; e != last; e = edges_[e].next) removed_.push_back(edges_[e].head);
        const int before = edges_[first].prev, after = edges_[last].next;
        const detail::ChainEnd ends[2] = {
            {edges_[first].tail, edges_[first].id, edges_[before].id, distance(before, p)},
            {edges_[last].head, edges_[last].id, edges_[after].id, distance(after, p)}};
        narrate_.chain_found(chain_ids_, chain_distances_, ends);
    }

    void merged(int survivor, int absorbed, int vertex, double d) {
        ++merges_;
        const int absorbed_id = edges_[absorbed].id;
        kill(absorbed);
        // As in 3-D: the distance is positive when concave, so the vertex's depth inside the chord.
        const MergeReason reason = d < -eps_ ? MergeReason::Concave : MergeReason::Coplanar;
        narrate_.edges_merged(edges_[survivor].id, {edges_[survivor].tail, edges_[survivor].head}, absorbed_id,
                              vertex, reason, -d, eps_);
    }

    void finish(Polygon2D& out) {
        int start = -1;
        for (std::size_t s = 0; s < edges_.size(); ++s)
            if (edges_[s].live && (start < 0 || edges_[s].tail < edges_[start].tail)) start = static_cast<int>(s);
        for (int e = start;; e = edges_[e].next) {
            out.vertices.push_back(edges_[e].tail);
            if (edges_[e].next == start) break;
        }
        out.iterations = iteration_;
        out.merges = merges_;
        narrate_.polygon_done(iteration_, static_cast<int>(out.vertices.size()), merges_, eps_);
    }

    std::vector<P2> pts_;
    double eps_;
    int dropped_axis_;
    detail::Narrator& narrate_;
    std::vector<Edge> edges_;
    std::vector<int> free_, stack_, orphans_, visible_;
    int next_id_ = 0, live_count_ = 0, iteration_ = 0, merges_ = 0;
    std::vector<int> chain_ids_, removed_;  // only with a listener
    std::vector<double> chain_distances_;
};

}  // namespace

Polygon2D detail::polygon_run(std::span<const Vec3> points, int dropped_axis, double tolerance,
                              detail::Narrator& narrate) {
    Run run(points, dropped_axis, tolerance, narrate);
    return run.build();
}

Polygon2D QuickHull2D::build(std::span<const Vec3> points, int dropped_axis, double tolerance,
                             HullListener* listener, const DimensionEvent* first) {
    detail::Narrator narrate;
    narrate.start(listener, points);
    if (first) narrate.dimension_found_if_polygon(*first);
    return detail::polygon_run(points, dropped_axis, tolerance, narrate);
}

}  // namespace hullscope
