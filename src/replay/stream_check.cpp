#include "hullscope/stream_check.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <unordered_set>

#include "hullscope/hull_state.hpp"
#include "hullscope/mutations.hpp"
#include "hullscope/text.hpp"

namespace hullscope {

namespace {

std::string num(double v) { return number_text(v, 4); }

bool processed(PointStatus s) {
    return s == PointStatus::Interior || s == PointStatus::Vertex || s == PointStatus::Coplanar;
}

class Judge {
public:
    Judge(std::span<const Vec3> points, const StreamCheckOptions& options)
        : state_(points.size()), positions_(points.begin(), points.end()), options_(options),
          tolerance_(options.tolerance) {}

    // False once something is found (report.finding).
    bool event(const Event& e, std::size_t step) {
        step_ = step;
        if (const auto* stage = std::get_if<StageEvent>(&e)) {
            step_ = step - 1;  // the stage before ends at the step before this one
            if (seen_stage_ && !judge_stage()) return false;
            step_ = step;
            seen_stage_ = true;
            stage_ = stage->number;
            visible_.clear();
            return true;
        }
        if (!contradictions(e)) return false;
        if (const auto* d = std::get_if<DimensionEvent>(&e)) dimension_ = d->dimension, tolerance_ = d->tolerance;
        if (const auto* v = std::get_if<VisibleFacesEvent>(&e)) visible_.assign(v->faces.begin(), v->faces.end());
        Sink sink{*this};
        apply_mutations(e, sink);
        if (const auto* done = std::get_if<DoneEvent>(&e)) {
            if (tolerance_ == 0) tolerance_ = done->tolerance;
            report.finished = true;
            return judge_stage() && judge_done();
        }
        return true;
    }

    void finish() {
        if (report.finding || report.finished) return;
        // Stopped before the run was done: what its last hull leaves outside.
        std::vector<int> outside;
        const double limit = this->limit();
        for (std::size_t p = 0; p < positions_.size(); ++p) {
            if (state_.status(static_cast<int>(p)) == PointStatus::Removed) continue;
            for (int f : state_.live_faces())
                if (state_.plane(f).distance(positions_[p]) > limit) {
                    outside.push_back(static_cast<int>(p));
                    break;
                }
        }
        report.still_outside = outside.size();
        std::string ids;
        for (std::size_t i = 0; i < outside.size() && i < 8; ++i) ids += (i ? ", " : "") + std::to_string(outside[i]);
        if (outside.size() > 8) ids += ", ...";
        found("incomplete", "the stream stops after step " + std::to_string(step_) + " without a done event; " +
                                plural(outside.size(), "input point is", "input points are") +
                                " still outside its last hull" + (ids.empty() ? "" : " (" + ids + ")"),
              -1, outside.empty() ? -1 : outside.front());
    }

    StreamCheckReport report;

private:
    // apply_mutations' sink: the state, and what changed since the stage was last judged.
    struct Sink {
        Judge& j;
        void create_face(int f, std::span<const int> polygon, const Plane& plane) {
            j.unindex(f);
            j.state_.create_face(f, polygon, plane);
            j.index(f);
        }
        void change_face(int f, std::span<const int> polygon, const Plane& plane) {
            j.unindex(f);
            j.state_.change_face(f, polygon, plane);
            j.index(f);
        }
        void delete_face(int f) {
            j.unindex(f);
            j.state_.delete_face(f);
        }
        void hand_over(int from, int to) { j.state_.hand_over(from, to); }
        void move_point(int p, PointStatus s, int f) {
            j.state_.move_point(p, s, f);
            j.moved_.push_back(p);
        }
        void add_point(int p, Vec3 at) {
            if (static_cast<std::size_t>(p) != j.positions_.size()) return;
            j.state_.add_point(p, at);
            j.positions_.push_back(at);
        }
        void remove_point(int p) { j.state_.remove_point(p); }
    };

    double limit() const { return tolerance_ * options_.factor; }
    static std::uint64_t key(int a, int b) {
        return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) | static_cast<std::uint32_t>(b);
    }
    void index(int f) {
        if (!state_.face_live(f)) return;
        changed_.insert(f);
        const auto& p = state_.polygon(f);
        for (std::size_t i = 0; i < p.size(); ++i) {
            const std::uint64_t k = key(p[i], p[(i + 1) % p.size()]);
            Owners& o = edges_[k];
            if (o.first < 0) o.first = f;
            else if (o.second < 0) o.second = f, doubled_.insert(k);
            else extra_owners_.emplace(k, f), doubled_.insert(k);
            if (p.size() == 2) break;  // a 2-D edge is one directed segment
        }
        for (int v : p) ++uses_[v];
    }
    void unindex(int f) {
        if (!state_.face_live(f)) return;
        changed_.insert(f);
        const auto& p = state_.polygon(f);
        for (std::size_t i = 0; i < p.size(); ++i) {
            const auto it = edges_.find(key(p[i], p[(i + 1) % p.size()]));
            if (it == edges_.end()) continue;
            Owners& o = it->second;
            if (o.first == f || o.second == f) {
                if (o.first == f) o.first = o.second;
                o.second = -1;
                if (const auto extra = extra_owners_.find(it->first); extra != extra_owners_.end()) {
                    o.second = extra->second;  // a third owner moves up
                    extra_owners_.erase(extra);
                }
            } else {
                for (auto [a, b] = extra_owners_.equal_range(it->first); a != b; ++a)
                    if (a->second == f) { extra_owners_.erase(a); break; }
            }
            if (o.first < 0) edges_.erase(it);
            if (p.size() == 2) break;
        }
        for (int v : p)
            if (--uses_[v] == 0) uses_.erase(v);
    }

    bool found(const char* what, std::string detail, int face = -1, int point = -1) {
        report.finding = StreamFinding{step_, stage_, what, std::move(detail), face, point};
        return false;
    }
    bool found(const char* what, std::string detail, int face, int point, double distance, double limit) {
        report.finding = StreamFinding{step_, stage_, what, std::move(detail), face, point, true, distance, limit};
        return false;
    }

    // A finished run has no point waiting: none still outside a face or never looked at, and
    // every coplanar point lies on a live face. (Points above a face were judged stage by stage.)
    // A point left outside (a vertex limit) lies above the face it is left outside of.
    bool judge_done() {
        for (std::size_t i = 0; i < positions_.size(); ++i) {
            const int p = static_cast<int>(i);
            const PointStatus s = state_.status(p);
            if (s == PointStatus::Assigned)
                return found("unfinished", "the run is done but point " + std::to_string(p) + " is still outside " +
                                               face_name(state_.assigned_face(p)) + " (assigned to it)",
                             state_.assigned_face(p), p);
            if (s == PointStatus::Unprocessed)
                return found("unfinished", "the run is done but point " + std::to_string(p) + " was never processed",
                             -1, p);
            if (s == PointStatus::Outside) {
                const int f = state_.assigned_face(p);
                const double d = live(f) ? state_.plane(f).distance(positions_[i]) : NAN;
                if (!(d > 0))
                    return found("outside", "point " + std::to_string(p) + " is left outside " + face_name(f) + " but " +
                                                (live(f) ? "lies " + num(-d) + " below its plane" : "that face is not live"),
                                 f, p);
            }
            if (s == PointStatus::Coplanar && !live(state_.assigned_face(p)))
                return found("unfinished", "the run is done but point " + std::to_string(p) + " is coplanar with " +
                                               face_name(state_.assigned_face(p)) + ", which is not live",
                             state_.assigned_face(p), p);
        }
        return true;
    }
    bool live(int f) const { return state_.face_live(f); }
    std::string face_name(int f) const { return std::string(dimension_ == 2 ? "edge " : "face ") + std::to_string(f); }

    bool contradictions(const Event& e) {
        auto need_live = [&](int f, const char* as) {
            return live(f) || found("contradiction", face_name(f) + " " + as + " is not live", f);
        };
        return std::visit(
            Overloaded{
                [&](const FacesCreatedEvent& x) {
                    for (int f : x.faces) {
                        if (f >= 0 && static_cast<std::size_t>(f) < made_.size() && made_[static_cast<std::size_t>(f)])
                            return found("contradiction", face_name(f) + " is made a second time", f);
                        if (f >= 0) {
                            if (static_cast<std::size_t>(f) >= made_.size()) made_.resize(static_cast<std::size_t>(f) + 1);
                            made_[static_cast<std::size_t>(f)] = 1;
                        }
                    }
                    return true;
                },
                [&](const FacesChangedEvent& x) {
                    for (int f : x.faces)
                        if (!need_live(f, "changed")) return false;
                    return true;
                },
                [&](const FacesDeletedEvent& x) {
                    for (int f : x.faces)
                        if (!live(f)) return found("contradiction", face_name(f) + " is deleted while not live (deleted twice?)", f);
                    return true;
                },
                [&](const PointsMovedEvent& x) {
                    for (std::size_t i = 0; i < x.faces.size() && i < x.points.size(); ++i)
                        if (!live(x.faces[i]))
                            return found("contradiction", "point " + std::to_string(x.points[i]) + " is given to " +
                                                               face_name(x.faces[i]) + ", which is not live",
                                         x.faces[i], x.points[i]);
                    return true;
                },
                [&](const ExtremePointEvent& x) { return need_live(x.face, "named by the extreme point"); },
                [&](const VisibleFacesEvent& x) {
                    for (int f : x.faces)
                        if (!need_live(f, "said to see the extreme point")) return false;
                    return true;
                },
                [&](const HorizonEvent& x) { return horizon(x); },
                [&](const MergeEvent& x) {
                    if (!need_live(x.face, "merged into") || !need_live(x.absorbed, "absorbed")) return false;
                    for (int f : x.also_absorbed)
                        if (!need_live(f, "absorbed")) return false;
                    return true;
                },
                [&](const InvertedFaceEvent& x) { return need_live(x.face, "found inverted"); },
                [](const auto&) { return true; },
            },
            e);
    }

    bool horizon(const HorizonEvent& x) {
        const std::unordered_set<int> visible(visible_.begin(), visible_.end());
        for (const HorizonEdge& h : x.edges) {
            if (!visible.empty() && !visible.count(h.inside))
                return found("contradiction", "the horizon's edge " + std::to_string(h.tail) + " -> " +
                                                  std::to_string(h.head) + " has " + face_name(h.inside) +
                                                  " inside, which does not see the extreme point",
                             h.inside);
            if (!live(h.outside) || visible.count(h.outside))
                return found("contradiction", "the horizon's edge " + std::to_string(h.tail) + " -> " +
                                                  std::to_string(h.head) + " has " + face_name(h.outside) +
                                                  " outside, which is not a live face that stays",
                             h.outside);
        }
        if (dimension_ == 2) {
            if (x.edges.size() != 2) return found("contradiction", "a 2-D horizon is two vertices, not " +
                                                                       std::to_string(x.edges.size()));
            return true;
        }
        for (std::size_t i = 0; i < x.edges.size(); ++i) {
            const HorizonEdge& a = x.edges[i];
            const HorizonEdge& b = x.edges[(i + 1) % x.edges.size()];
            if (a.head != b.tail)
                return found("contradiction", "the horizon is not one closed loop: edge " + std::to_string(i) + " ends at " +
                                                  std::to_string(a.head) + ", the next starts at " + std::to_string(b.tail));
        }
        return true;
    }

    // The hull as the stage left it.
    bool judge_stage() {
        ++report.stages;
        const bool ok = dimension_ >= 2 ? (topology() && geometry()) : true;
        changed_.clear();
        moved_.clear();
        return ok;
    }

    bool topology() {
        // Edges two faces held at once during the stage: a finding if both still do.
        for (std::uint64_t edge : doubled_) {
            const auto it = edges_.find(edge);
            if (it != edges_.end() && it->second.second >= 0)
                return found("twin", "the directed edge " + std::to_string(edge >> 32) + " -> " +
                                         std::to_string(edge & 0xffffffffu) + " is in two live faces, " +
                                         std::to_string(it->second.first) + " and " + std::to_string(it->second.second),
                             it->second.second);
        }
        doubled_.clear();
        for (int f : changed_) {
            if (!live(f)) continue;
            const auto& p = state_.polygon(f);
            if (dimension_ == 3 && p.size() < 3)
                return found("twin", face_name(f) + " has " + std::to_string(p.size()) + " vertices", f);
            if (dimension_ == 2 && p.size() != 2)
                return found("twin", face_name(f) + " has " + std::to_string(p.size()) + " vertices, not 2", f);
            for (std::size_t i = 0; i < p.size() && dimension_ == 3; ++i) {
                const int a = p[i], b = p[(i + 1) % p.size()];
                if (!edges_.count(key(b, a)))
                    return found("twin", "the edge " + std::to_string(a) + " -> " + std::to_string(b) + " of " +
                                             face_name(f) + " has no reverse edge in a live face: the hull is not closed",
                                 f);
            }
        }
        const long faces = static_cast<long>(state_.live_faces().size());
        if (dimension_ == 3 && faces > 0) {
            const long v = static_cast<long>(uses_.size()), e = static_cast<long>(edges_.size() / 2);
            if (v - e + faces != 2)
                return found("euler", "V - E + F = " + std::to_string(v) + " - " + std::to_string(e) + " + " +
                                          std::to_string(faces) + " = " + std::to_string(v - e + faces) + ", not 2");
        }
        if (dimension_ == 2 && faces > 0) {
            // One closed loop: every vertex starts one edge and ends one.
            std::unordered_map<int, int> starts, ends;
            for (const auto& [edge, owners] : edges_)
                ++starts[static_cast<int>(edge >> 32)], ++ends[static_cast<int>(edge & 0xffffffffu)];
            for (auto [v, n] : starts)
                if (n != 1 || ends[v] != 1)
                    return found("twin", "vertex " + std::to_string(v) + " starts " + std::to_string(n) + " and ends " +
                                             std::to_string(ends[v]) + " edges: the polygon is not one closed loop",
                                 -1, v);
        }
        return true;
    }

    bool geometry() {
        const double limit = this->limit();
        const std::vector<int> live_faces = state_.live_faces();
        auto above = [&](int f, int p) { return state_.plane(f).distance(positions_[static_cast<std::size_t>(p)]); };
        for (int f : changed_) {
            if (!live(f)) continue;
            const auto& polygon = state_.polygon(f);
            for (int v : polygon)
                if (const double d = std::fabs(above(f, v)); d > limit)
                    return found("flat", "vertex " + std::to_string(v) + " is " + num(d) + " off the plane of " + face_name(f) +
                                             " (limit " + num(limit) + ")",
                                 f, v, d, limit);
            // Convex: each neighbour's vertices on or behind the face's plane, and the face's
            // behind the neighbour's.
            for (std::size_t i = 0; i < polygon.size() && dimension_ == 3; ++i) {
                const auto it = edges_.find(key(polygon[(i + 1) % polygon.size()], polygon[i]));
                if (it == edges_.end()) continue;
                const int g = it->second.first;
                for (auto [a, b] : {std::pair{f, g}, std::pair{g, f}})
                    for (int v : state_.polygon(b))
                        if (const double d = above(a, v); d > limit)
                            return found("convex", "the edge between " + face_name(a) + " and " + face_name(b) +
                                                       " is concave: vertex " + std::to_string(v) + " is " + num(d) +
                                                       " above (limit " + num(limit) + ")",
                                         a, v, d, limit);
            }
        }
        // Processed points: those of this stage against every face, all against changed faces.
        auto check_point = [&](int p, std::span<const int> faces) {
            for (int f : faces)
                if (live(f))
                    if (const double d = above(f, p); d > limit)
                        return found("outside", "point " + std::to_string(p) + " is " + num(d) + " above " + face_name(f) +
                                                    " (limit " + num(limit) + ")",
                                     f, p, d, limit);
            return true;
        };
        std::sort(moved_.begin(), moved_.end());
        moved_.erase(std::unique(moved_.begin(), moved_.end()), moved_.end());
        for (int p : moved_)
            if (p >= 0 && static_cast<std::size_t>(p) < positions_.size() && processed(state_.status(p)) &&
                !check_point(p, live_faces))
                return false;
        if (!changed_.empty()) {
            const std::vector<int> changed(changed_.begin(), changed_.end());
            for (std::size_t p = 0; p < positions_.size(); ++p)
                if (processed(state_.status(static_cast<int>(p))) && !check_point(static_cast<int>(p), changed)) return false;
        }
        return true;
    }

    HullState state_;
    std::vector<Vec3> positions_;
    StreamCheckOptions options_;
    int dimension_ = 3, stage_ = 0;
    double tolerance_ = 0;
    bool seen_stage_ = false;
    std::size_t step_ = 0;
    std::vector<char> made_;
    std::vector<int> visible_;
    struct Owners {
        int first = -1, second = -1;
    };
    std::unordered_map<std::uint64_t, Owners> edges_;  // directed edge -> the live faces that hold it
    std::unordered_multimap<std::uint64_t, int> extra_owners_;  // a third owner and more (a finding)
    std::unordered_set<std::uint64_t> doubled_;       // edges held twice at some moment of the stage
    std::unordered_map<int, int> uses_;  // vertex -> live faces holding it
    std::unordered_set<int> changed_;    // faces made, changed or deleted since the last judgement
    std::vector<int> moved_;             // points moved since then
};

}  // namespace

StreamCheckReport check_stream(std::span<const Vec3> points, const EventLog& log, const StreamCheckOptions& options) {
    Judge judge(points, options);
    std::size_t step = 0;
    for (const Event& e : log.events()) {
        ++step;
        ++judge.report.steps;
        if (!judge.event(e, step)) return judge.report;
    }
    judge.finish();
    return judge.report;
}

}  // namespace hullscope
