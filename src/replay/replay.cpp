#include "hullscope/replay.hpp"

#include <algorithm>
#include <bit>
#include <cstdint>
#include <fstream>
#include <iostream>
#include <iterator>
#include <utility>
#include <variant>

#include "hullscope/mutations.hpp"
#include "hullscope/point_io.hpp"
#include "hullscope/trace_io.hpp"

namespace hullscope {

namespace {

// Keyframes (see Impl::build): the cost model counts one unit per live face a restore writes
// and per bitset word it reads, and kWalkCost units per face record walked (a record is a
// scattered read-modify-write of the live list, a restored face a sequential write).
constexpr std::uint64_t kWalkCost = 4;
// A keyframe is due once the records since the last one number an eighth of what restoring
// one costs: a seek restores the nearer keyframe and walks at most half a gap, a quarter of a
// restore (kWalkCost / 16), so it costs at most about 1.25 restores, and keyframes hold about
// a bit per face id each. Floors: kMinKeyframeOps records (walking that many costs a few
// microseconds), and twice the keyframe's bitset words, so that keyframes never hold more
// bytes than the face records between them.
constexpr std::uint64_t kKeyframeGap = 8;
constexpr std::uint64_t kMinKeyframeOps = 2048;

}  // namespace

std::string_view point_status_name(PointStatus status) { return enum_name(status); }

struct Replay::Impl {
    std::vector<Vec3> points;
    std::size_t input_points = 0;  // the points given; those past them come by points_added
    EventLog log;
    std::size_t event_count = 0;

    // The run.
    int dimension = 3;
    Fallback fallback = Fallback::None;
    Vec3 normal{};
    int dropped_axis = -1;
    double tolerance = 0;

    // Every polygon a face ever had, grouped by face: face f's versions are
    // versions[version_begin[f] .. version_begin[f + 1]), in the order they were set (so by
    // step). A live face's polygon at step k is its last version set at or before k, so the
    // state needs no per-face version and moving does not touch it. A version points at its
    // polygon and plane in the event that set them (the log owns them and never moves them):
    // copies of both were a third of the index.
    struct Version {
        const int* polygon;
        const Plane* plane;
        std::uint32_t size;
        std::uint32_t step;  // the step that set it
    };
    std::vector<Version> versions;
    std::vector<std::uint32_t> version_begin;       // by face id, faces + 1
    std::vector<std::uint32_t> face_created_step;  // by face id
    std::vector<int> face_created_iteration;

    // Face records: event i makes or unmakes the faces ops[op_offset[i] .. op_offset[i + 1]):
    // each record toggles its face's liveness (polygon changes of a live face need none), the
    // same record forward and back, so a walk over many steps is one loop over the records.
    std::vector<int> ops;
    std::vector<std::uint64_t> op_offset;

    // Point histories: point p's records [hist_offset[p], hist_offset[p + 1]), by step.
    struct Rec {
        std::uint32_t step;
        int face;
        PointStatus status;
    };
    std::vector<std::uint64_t> hist_offset;
    std::vector<Rec> hist;
    // The points event i changed: changed[changed_offset[i] .. changed_offset[i + 1]).
    std::vector<std::uint64_t> changed_offset;
    std::vector<int> changed;

    // Keyframes: the live faces at step `step` as a bitset by face id, the words
    // kf_bits[offset .. offset + words) (faces from 64 * words on are not live), `live` of
    // them set. Keyframe 0 is step 0 (empty).
    struct Keyframe {
        std::size_t step;
        std::uint64_t offset;
        std::uint32_t words, live;
    };
    std::vector<Keyframe> keyframes;
    std::vector<std::uint64_t> kf_bits;

    // The current state: the live faces as a bitset by face id, and as a list (unordered) with
    // each live face's index in it.
    // Coplanar hand-overs (faces_deleted with `into`): face f was absorbed into alias_parent[f]
    // at step alias_step[f] (kNever: not absorbed), and its coplanar points went with it. Steps
    // grow towards the roots; alias_jump[f] is an ancestor reached in one hop (alias_jump_step[f]:
    // the step of the last hand-over on the way), so following the aliases takes O(log depth).
    static constexpr std::uint32_t kNever = 0xFFFFFFFFu;
    std::vector<int> alias_parent, alias_jump;
    std::vector<std::uint32_t> alias_step, alias_jump_step;
    // The face a point recorded coplanar with f at step `since` is coplanar with at step k.
    int resolve(int f, std::uint32_t since, std::uint32_t k) const {
        if (f < 0 || static_cast<std::size_t>(f) >= alias_parent.size() || alias_step[f] <= since) return f;
        while (alias_parent[f] >= 0 && alias_step[f] <= k)
            f = alias_jump_step[f] <= k ? alias_jump[f] : alias_parent[f];
        return f;
    }
    void build_alias_jumps(std::span<const int> absorbed_order);

    std::size_t step = 0;
    std::vector<std::uint64_t> live_bits;
    std::vector<int> live;
    std::vector<int> live_pos;  // by face id: index in live (meaningful while live)

    // The step of the algorithm under way at the current step (event indices, or -1): its
    // stage, the iteration's decisions so far, the cone's mutations (the first faces deleted and
    // made after the horizon), the merge or repair whose test or mutations the current event is.
    struct Context {
        int iteration = 0;
        long stage = -1, ep = -1, visible = -1, horizon = -1, cone_deleted = -1, cone_made = -1, merge = -1,
             inverted = -1;
    } ctx;

    void build();
    void toggle(int f);
    void move_to(std::size_t k);
    void restore_keyframe(std::size_t j);
    void refresh_context();
    bool is_live(int f) const {
        return f >= 0 && static_cast<std::size_t>(f) < live_pos.size() &&
               (live_bits[static_cast<std::size_t>(f) >> 6] >> (f & 63) & 1u);
    }
    // The version of live face f at the current step.
    const Version& version_of(int f) const {
        const Version* first = versions.data() + version_begin[f];
        const Version* last = versions.data() + version_begin[f + 1];
        if (last - first > 1) {
            const auto at = static_cast<std::uint32_t>(step);
            const Version* it =
                std::upper_bound(first, last, at, [](std::uint32_t s, const Version& v) { return s < v.step; });
            if (it != first) return it[-1];
        }
        return *first;
    }
    const Event& event(std::size_t i) const { return log.events()[i]; }
};

// Face f comes to life, or leaves it.
void Replay::Impl::toggle(int f) {
    std::uint64_t& word = live_bits[static_cast<std::size_t>(f) >> 6];
    const std::uint64_t bit = std::uint64_t(1) << (f & 63);
    if (word & bit) {
        const int pos = live_pos[f];
        const int last = live.back();
        live[pos] = last;
        live_pos[last] = pos;
        live.pop_back();
    } else {
        live_pos[f] = static_cast<int>(live.size());
        live.push_back(f);
    }
    word ^= bit;
}

// Jump pointers on the alias forest (skew-binary, as in Myers' "An applicative random-access
// stack"). Parents are absorbed after their children, so reverse absorption order visits each
// parent before its children. No hand-over: no arrays are kept.
void Replay::Impl::build_alias_jumps(std::span<const int> absorbed_order) {
    if (absorbed_order.empty()) {
        alias_parent = {}, alias_step = {}, alias_jump = {}, alias_jump_step = {};
        return;
    }
    const std::size_t faces = alias_parent.size();
    alias_jump.assign(faces, -1);
    alias_jump_step.assign(faces, kNever);
    std::vector<int> depth(faces, 0);
    for (std::size_t f = 0; f < faces; ++f) alias_jump[f] = static_cast<int>(f);
    for (std::size_t i = absorbed_order.size(); i-- > 0;) {
        const int x = absorbed_order[i], p = alias_parent[x];
        depth[x] = depth[p] + 1;
        const int jp = alias_jump[p], jjp = alias_jump[jp];
        if (alias_parent[p] >= 0 && depth[p] - depth[jp] == depth[jp] - depth[jjp]) {
            alias_jump[x] = jjp;
            alias_jump_step[x] = alias_jump_step[jp];  // the last (largest) step on the way
        } else {
            alias_jump[x] = p;
            alias_jump_step[x] = alias_step[x];
        }
    }
}

// Walks the events once, applying their mutations (apply_mutations) and recording what each
// changes.
void Replay::Impl::build() {
    auto events = log.events();
    event_count = events.size();

    // Face ids are dense (never reused, counted from 0): size the per-face arrays by the
    // largest id made; points by the input and those the stream adds.
    int max_face = -1;
    std::size_t added = 0;
    for (const Event& ev : events) {
        if (const auto* c = std::get_if<FacesCreatedEvent>(&ev))
            for (int f : c->faces) max_face = std::max(max_face, f);
        else if (const auto* a = std::get_if<PointsAddedEvent>(&ev))
            added += a->points.size();
    }
    points.reserve(points.size() + added);
    const std::size_t n_input = points.size(), n = n_input + added;
    input_points = n_input;
    const std::size_t faces = static_cast<std::size_t>(max_face + 1);
    live_bits.assign((faces + 63) / 64, 0);
    live_pos.assign(faces, -1);
    face_created_step.assign(faces, 0);
    face_created_iteration.assign(faces, 0);

    // The walk's own state: each face's version now (-1: not live; indices in the order set,
    // regrouped by face at the end) and each point's status now.
    std::vector<int> cur(faces, -1);
    std::vector<int> version_face;  // by version, in the order set: its face
    // A point an edit adds is absent (Removed) until its points_added event, where it comes in
    // unprocessed: before it the picture is the one the run had before the edit.
    std::vector<PointStatus> status(n, PointStatus::Unprocessed);
    std::fill(status.begin() + static_cast<std::ptrdiff_t>(n_input), status.end(), PointStatus::Removed);
    std::vector<int> assigned(n, -1);
    struct TmpRec {
        std::uint32_t point, at;
        int face;
        PointStatus status;
    };
    std::vector<TmpRec> recs;
    op_offset.assign(1, 0);
    op_offset.reserve(event_count + 1);
    changed_offset.assign(1, 0);
    changed_offset.reserve(event_count + 1);
    keyframes.assign(1, Keyframe{0, 0, 0, 0});
    std::size_t ops_at_keyframe = 0, max_live = 0;

    std::uint32_t at = 0;  // the step being recorded
    int iteration = 0;
    alias_parent.assign(faces, -1);
    alias_step.assign(faces, kNever);
    std::vector<int> absorbed_order;  // faces handed over, in the order they were
    struct Sink {
        Impl& m;
        std::uint32_t& at;
        int& iteration;
        std::vector<int>& cur;
        std::vector<int>& version_face;
        std::vector<PointStatus>& status;
        std::vector<int>& assigned;
        std::vector<TmpRec>& recs;
        std::size_t& max_live;
        std::vector<int>& absorbed_order;
        std::size_t n_input;
        bool face_ok(int f) const { return f >= 0 && static_cast<std::size_t>(f) < cur.size(); }
        bool point_ok(int p) const { return p >= 0 && static_cast<std::size_t>(p) < status.size(); }
        void set(int f, std::span<const int> polygon, const Plane& plane) {
            if (cur[f] < 0) {
                m.face_created_step[f] = at;
                m.face_created_iteration[f] = iteration;
                m.ops.push_back(f);  // made: a record; a new polygon of a live face needs none
                m.toggle(f);
                max_live = std::max(max_live, m.live.size());
            }
            m.versions.push_back({polygon.data(), &plane, static_cast<std::uint32_t>(polygon.size()), at});
            version_face.push_back(f);
            cur[f] = static_cast<int>(m.versions.size() - 1);
        }
        void create_face(int f, std::span<const int> polygon, const Plane& plane) {
            if (face_ok(f)) set(f, polygon, plane);
        }
        void change_face(int f, std::span<const int> polygon, const Plane& plane) {
            if (face_ok(f) && cur[f] >= 0) set(f, polygon, plane);
        }
        void delete_face(int f) {
            if (!face_ok(f) || cur[f] < 0) return;
            cur[f] = -1;
            m.ops.push_back(f);
            m.toggle(f);
        }
        void hand_over(int from, int to) {
            if (!face_ok(from) || !face_ok(to) || m.alias_parent[from] >= 0 || m.alias_parent[to] >= 0) return;
            m.alias_parent[from] = to;
            m.alias_step[from] = at;
            absorbed_order.push_back(from);
        }
        void move_point(int p, PointStatus s, int f) {
            // A coplanar point's face may have moved on by a hand-over since, so the walk cannot
            // tell a repeat: coplanar records are always kept.
            if (!point_ok(p) || (status[p] == s && assigned[p] == f && s != PointStatus::Coplanar)) return;
            status[p] = s;
            assigned[p] = f;
            recs.push_back({static_cast<std::uint32_t>(p), at, f, s});
        }
        void add_point(int p, Vec3 position) {
            if (static_cast<std::size_t>(p) != m.points.size() || !point_ok(p)) return;  // the next free id
            m.points.push_back(position);
            move_point(p, PointStatus::Unprocessed, -1);  // present from this step on
        }
        void remove_point(int p) { move_point(p, PointStatus::Removed, -1); }
    } sink{*this, at, iteration, cur, version_face, status, assigned, recs, max_live, absorbed_order, n_input};
    std::size_t made = 0;  // 1 + the largest face id made so far: the bitset words in use

    for (std::size_t i = 0; i < event_count; ++i) {
        at = static_cast<std::uint32_t>(i + 1);
        const Event& event = events[i];
        if (const auto* d = std::get_if<DimensionEvent>(&event)) {
            dimension = d->dimension;
            fallback = d->fallback;
            normal = d->normal;
            dropped_axis = d->dropped_axis;
            tolerance = d->tolerance;
        } else if (const auto* st = std::get_if<StageEvent>(&event)) {
            if (st->kind == StageKind::Iteration) iteration = st->number;
        } else if (const auto* done = std::get_if<DoneEvent>(&event)) {
            if (tolerance == 0) tolerance = done->tolerance;
        }
        apply_mutations(event, sink);
        op_offset.push_back(ops.size());
        changed_offset.push_back(recs.size());
        // A keyframe once the records since the last one outnumber an eighth of a restore
        // (kKeyframeGap) and the floors; its bitset covers the faces made so far.
        const std::size_t since = ops.size() - ops_at_keyframe;
        if (since == 0) continue;
        for (std::size_t o = op_offset[i]; o < ops.size(); ++o)
            made = std::max(made, static_cast<std::size_t>(ops[o]) + 1);
        const std::size_t words = (made + 63) / 64;
        if (since >= std::max<std::size_t>({kMinKeyframeOps, 2 * words, (live.size() + words) / kKeyframeGap})) {
            keyframes.push_back({at, kf_bits.size(), static_cast<std::uint32_t>(words),
                                 static_cast<std::uint32_t>(live.size())});
            kf_bits.insert(kf_bits.end(), live_bits.begin(), live_bits.begin() + static_cast<std::ptrdiff_t>(words));
            ops_at_keyframe = ops.size();
        }
    }
    // A 2-D run has edges (2 vertices a face) even when its dimension event is missing.
    if (!versions.empty() && dimension == 3 && versions.front().size == 2) dimension = 2;

    // Versions regrouped by face (a stable counting sort: each face's stay in the order set).
    version_begin.assign(faces + 1, 0);
    for (int f : version_face) ++version_begin[static_cast<std::size_t>(f) + 1];
    for (std::size_t f = 0; f < faces; ++f) version_begin[f + 1] += version_begin[f];
    {
        std::vector<Version> grouped(versions.size());
        std::vector<std::uint32_t> fill(version_begin.begin(), version_begin.end() - 1);
        for (std::size_t v = 0; v < versions.size(); ++v) grouped[fill[version_face[v]]++] = versions[v];
        versions = std::move(grouped);
    }

    build_alias_jumps(absorbed_order);

    // Point histories, grouped by point; a stable counting sort keeps each point's by step.
    changed.resize(recs.size());
    for (std::size_t r = 0; r < recs.size(); ++r) changed[r] = static_cast<int>(recs[r].point);
    hist_offset.assign(n + 1, 0);
    for (const TmpRec& r : recs) ++hist_offset[r.point + 1];
    for (std::size_t p = 0; p < n; ++p) hist_offset[p + 1] += hist_offset[p];
    hist.resize(recs.size());
    {
        std::vector<std::uint64_t> fill(hist_offset.begin(), hist_offset.end() - 1);
        for (const TmpRec& r : recs) hist[fill[r.point]++] = {r.at, r.face, r.status};
    }

    // Back to step 0. The live list keeps room for the most faces ever live, so that no move
    // allocates.
    std::fill(live_bits.begin(), live_bits.end(), 0);
    live.clear();
    live.reserve(max_live);
    step = 0;
    ops.shrink_to_fit();
    kf_bits.shrink_to_fit();
    keyframes.shrink_to_fit();
    refresh_context();
}

void Replay::Impl::restore_keyframe(std::size_t j) {
    const Keyframe& kf = keyframes[j];
    const std::uint64_t* bits = kf_bits.data() + kf.offset;
    const std::size_t words = kf.words;
    // The words past the keyframe's are cleared through the live list when it is the shorter
    // (so that stepping back to an early keyframe, say step 0, costs little), else wholesale.
    if (live.size() < live_bits.size() - words) {
        for (int f : live)
            if (static_cast<std::size_t>(f) >= 64 * words) live_bits[static_cast<std::size_t>(f) >> 6] = 0;
    } else {
        std::fill(live_bits.begin() + static_cast<std::ptrdiff_t>(words), live_bits.end(), 0);
    }
    std::copy(bits, bits + words, live_bits.begin());
    // The set bits in order: the live list comes out sorted by id, and live_pos is written in
    // ascending order (both sequential: a restore costs about a memory pass over them).
    live.resize(kf.live);
    int* out = live.data();
    int* pos = live_pos.data();
    int i = 0;
    for (std::size_t w = 0; w < words; ++w) {
        const int base = static_cast<int>(w * 64);
        for (std::uint64_t b = bits[w]; b != 0; b &= b - 1) {
            const int f = base + std::countr_zero(b);
            out[i] = f;
            pos[f] = i++;
        }
    }
    step = kf.step;
}

// To step k by the cheapest of: walking from here, or from the keyframe before or after k.
void Replay::Impl::move_to(std::size_t k) {
    auto ops_between = [&](std::size_t a, std::size_t b) {
        return a < b ? op_offset[b] - op_offset[a] : op_offset[a] - op_offset[b];
    };
    std::uint64_t best = kWalkCost * ops_between(step, k);
    std::size_t best_kf = keyframes.size();  // none: walk from here
    const std::size_t after = static_cast<std::size_t>(
        std::upper_bound(keyframes.begin(), keyframes.end(), k,
                         [](std::size_t s, const Keyframe& kf) { return s < kf.step; }) -
        keyframes.begin());
    for (std::size_t j : {after - 1, after}) {  // after >= 1: keyframe 0 is step 0
        if (j >= keyframes.size()) continue;
        const Keyframe& kf = keyframes[j];
        const std::uint64_t cost = std::uint64_t(kf.live) + kf.words + kWalkCost * ops_between(kf.step, k);
        if (cost < best) {
            best = cost;
            best_kf = j;
        }
    }
    if (best_kf < keyframes.size()) restore_keyframe(best_kf);
    // The records between here and k, in one loop: each toggles its face, forward or back.
    if (step < k) {
        for (std::uint64_t o = op_offset[step], end = op_offset[k]; o < end; ++o) toggle(ops[o]);
    } else {
        for (std::uint64_t o = op_offset[step], end = op_offset[k]; o > end; --o) toggle(ops[o - 1]);
    }
    step = k;
}

// One scan back from the current event to its stage event (so bounded by the stage's length),
// keeping the latest event of each kind met on the way.
void Replay::Impl::refresh_context() {
    ctx = Context{};
    if (step == 0) return;
    bool decided = false;             // a decision met between the current event and here
    bool decided_but_repair = false;  // one that is not an inverted face's repairing merge
    long cone_deleted = -1, cone_made = -1;
    const DoneEvent* done = nullptr;  // the current event, at the end: its count is the number
    for (std::size_t j = step; j-- > 0;) {
        const Event& ev = event(j);
        const long at = static_cast<long>(j);
        if (const auto* stage = std::get_if<StageEvent>(&ev)) {
            ctx.stage = at;
            ctx.iteration = done ? done->iterations : stage->number;
            break;
        }
        if (const auto* d = std::get_if<DoneEvent>(&ev)) {
            if (done || j + 1 != step) break;  // an earlier run's end (a stream without stages)
            done = d;
            ctx.iteration = d->iterations;
            continue;
        }
        if (const auto* m = std::get_if<MergeEvent>(&ev)) {
            if (!decided) ctx.merge = at;
            decided = true;
            if (m->reason != MergeReason::Inverted) decided_but_repair = true;
            continue;
        }
        if (std::holds_alternative<InvertedFaceEvent>(ev)) {
            if (!decided_but_repair) ctx.inverted = at;
        } else if (std::holds_alternative<ExtremePointEvent>(ev)) {
            if (ctx.ep < 0) ctx.ep = at;
        } else if (std::holds_alternative<VisibleFacesEvent>(ev)) {
            if (ctx.visible < 0) ctx.visible = at;
        } else if (std::holds_alternative<HorizonEvent>(ev)) {
            if (ctx.horizon < 0) {
                ctx.horizon = at;
                ctx.cone_deleted = cone_deleted, ctx.cone_made = cone_made;  // the first after it
            }
        } else if (std::holds_alternative<FacesDeletedEvent>(ev)) {
            if (ctx.horizon < 0) cone_deleted = at;
        } else if (std::holds_alternative<FacesCreatedEvent>(ev)) {
            if (ctx.horizon < 0) cone_made = at;
        }
        if (event_info(ev).layer == Layer::Decision) decided = decided_but_repair = true;
    }
}

// ---- Replay ---------------------------------------------------------------------------------

Replay::Replay(std::vector<Vec3> points, EventLog log) : impl_(new Impl) {
    impl_->points = std::move(points);
    impl_->log = std::move(log);
    try {
        impl_->build();
    } catch (...) {
        delete impl_;
        throw;
    }
}

Replay::Replay(Run run) : Replay(std::move(run.points), std::move(run.log)) {}

Replay::Replay(Replay&& o) noexcept : impl_(std::exchange(o.impl_, nullptr)) {}

Replay& Replay::operator=(Replay&& o) noexcept {
    if (this != &o) {
        delete impl_;
        impl_ = std::exchange(o.impl_, nullptr);
    }
    return *this;
}

Replay::~Replay() { delete impl_; }

std::size_t Replay::step_count() const { return impl_->event_count + 1; }
std::size_t Replay::step() const { return impl_->step; }

void Replay::seek(std::size_t k) {
    k = std::min(k, impl_->event_count);
    if (k == impl_->step) return;
    impl_->move_to(k);
    impl_->refresh_context();
}

bool Replay::forward() {
    if (impl_->step >= impl_->event_count) return false;
    impl_->move_to(impl_->step + 1);
    impl_->refresh_context();
    return true;
}

bool Replay::back() {
    if (impl_->step == 0) return false;
    impl_->move_to(impl_->step - 1);
    impl_->refresh_context();
    return true;
}

const EventLog& Replay::log() const { return impl_->log; }

std::vector<ReplayFace> Replay::face_versions(int id) const {
    const Impl& m = *impl_;
    std::vector<ReplayFace> out;
    if (id < 0 || static_cast<std::size_t>(id) + 1 >= m.version_begin.size()) return out;
    const auto f = static_cast<std::size_t>(id);
    for (std::uint32_t v = m.version_begin[f]; v < m.version_begin[f + 1]; ++v) {
        const Impl::Version& x = m.versions[v];
        out.push_back({id, std::span<const int>(x.polygon, x.size), *x.plane, m.face_created_iteration[f],
                       m.face_created_step[f], x.step});
    }
    return out;
}
EventLog::Events Replay::events() const { return impl_->log.events(); }
std::span<const Vec3> Replay::points() const { return impl_->points; }

Replay::Memory Replay::memory() const {
    const Impl& m = *impl_;
    auto bytes = [](const auto& v) { return v.capacity() * sizeof(v[0]); };
    Memory out;
    out.point_history = bytes(m.hist) + bytes(m.hist_offset) + bytes(m.changed) + bytes(m.changed_offset) +
                        bytes(m.alias_parent) + bytes(m.alias_jump) + bytes(m.alias_step) + bytes(m.alias_jump_step);
    out.face_changes = bytes(m.ops) + bytes(m.op_offset);
    out.polygons = bytes(m.versions) + bytes(m.version_begin) + bytes(m.face_created_step) +
                   bytes(m.face_created_iteration);
    out.keyframes = bytes(m.kf_bits) + bytes(m.keyframes);
    out.state = bytes(m.live_bits) + bytes(m.live) + bytes(m.live_pos);
    out.keyframe_count = m.keyframes.size();
    return out;
}

// ---- State ----------------------------------------------------------------------------------

std::size_t Replay::State::step() const { return r_->impl_->step; }

const Event* Replay::State::event() const {
    const auto& m = *r_->impl_;
    return m.step == 0 ? nullptr : &m.event(m.step - 1);
}

std::string_view Replay::State::event_type() const {
    const Event* e = event();
    return e ? event_type_name(*e, dimension()) : std::string_view();
}

int Replay::State::iteration() const { return r_->impl_->ctx.iteration; }

const StageEvent* Replay::State::stage() const {
    const auto& m = *r_->impl_;
    return m.ctx.stage < 0 ? nullptr : std::get_if<StageEvent>(&m.event(static_cast<std::size_t>(m.ctx.stage)));
}

int Replay::State::dimension() const { return r_->impl_->dimension; }
Fallback Replay::State::fallback() const { return r_->impl_->fallback; }
Vec3 Replay::State::normal() const { return r_->impl_->normal; }
int Replay::State::dropped_axis() const { return r_->impl_->dropped_axis; }
double Replay::State::tolerance() const { return r_->impl_->tolerance; }
std::size_t Replay::State::point_count() const { return r_->impl_->points.size(); }

std::size_t Replay::State::face_count() const { return r_->impl_->live.size(); }

std::span<const int> Replay::State::live_face_ids() const { return r_->impl_->live; }

ReplayFace Replay::State::face_by_id(int id) const {
    const auto& m = *r_->impl_;
    if (!face_live(id)) return {};
    const auto& v = m.version_of(id);
    return {id, std::span<const int>(v.polygon, v.size), *v.plane, m.face_created_iteration[id], m.face_created_step[id],
            v.step};
}

ReplayFace Replay::State::face(std::size_t i) const { return face_by_id(r_->impl_->live[i]); }

std::vector<ReplayFace> Replay::State::faces() const {
    std::vector<ReplayFace> out;
    out.reserve(face_count());
    for (int f : r_->impl_->live) out.push_back(face_by_id(f));
    return out;
}

bool Replay::State::face_live(int id) const {
    return r_->impl_->is_live(id);
}

bool Replay::State::in_iteration() const { return r_->impl_->ctx.ep >= 0; }

const ExtremePointEvent* Replay::State::extreme_point() const {
    const auto& m = *r_->impl_;
    return m.ctx.ep < 0 ? nullptr : std::get_if<ExtremePointEvent>(&m.event(m.ctx.ep));
}

std::span<const int> Replay::State::visible_faces() const {
    const auto& m = *r_->impl_;
    return m.ctx.visible < 0 ? std::span<const int>() : std::get<VisibleFacesEvent>(m.event(m.ctx.visible)).faces;
}

std::span<const double> Replay::State::visible_distances() const {
    const auto& m = *r_->impl_;
    return m.ctx.visible < 0 ? std::span<const double>()
                             : std::get<VisibleFacesEvent>(m.event(m.ctx.visible)).distances;
}

std::span<const HorizonEdge> Replay::State::horizon() const {
    const auto& m = *r_->impl_;
    return m.ctx.horizon < 0 ? std::span<const HorizonEdge>() : std::get<HorizonEvent>(m.event(m.ctx.horizon)).edges;
}

std::span<const int> Replay::State::new_faces() const {
    const auto& m = *r_->impl_;
    return m.ctx.cone_made < 0 ? std::span<const int>()
                               : std::get<FacesCreatedEvent>(m.event(static_cast<std::size_t>(m.ctx.cone_made))).faces;
}

std::span<const int> Replay::State::deleted_faces() const {
    const auto& m = *r_->impl_;
    return m.ctx.cone_deleted < 0
               ? std::span<const int>()
               : std::get<FacesDeletedEvent>(m.event(static_cast<std::size_t>(m.ctx.cone_deleted))).faces;
}

const MergeEvent* Replay::State::merge() const {
    const auto& m = *r_->impl_;
    return m.ctx.merge < 0 ? nullptr : std::get_if<MergeEvent>(&m.event(m.ctx.merge));
}

const InvertedFaceEvent* Replay::State::inverted_face() const {
    const auto& m = *r_->impl_;
    return m.ctx.inverted < 0 ? nullptr : std::get_if<InvertedFaceEvent>(&m.event(m.ctx.inverted));
}

ReplayPoint Replay::State::point(int p) const {
    const auto& m = *r_->impl_;
    if (p < 0 || static_cast<std::size_t>(p) >= m.points.size()) return {};
    const auto* first = m.hist.data() + m.hist_offset[p];
    const auto* last = m.hist.data() + m.hist_offset[p + 1];
    const auto step = static_cast<std::uint32_t>(m.step);
    // The last record at or before this step.
    const auto* it = std::upper_bound(first, last, step, [](std::uint32_t s, const Impl::Rec& r) { return s < r.step; });
    if (it == first) return {static_cast<std::size_t>(p) < m.input_points ? PointStatus::Unprocessed : PointStatus::Removed, -1};
    --it;
    if (it->status == PointStatus::Coplanar) return {it->status, m.resolve(it->face, it->step, step)};
    return {it->status, it->face};
}

void Replay::State::fill_points(std::span<PointStatus> status, std::span<int> face) const {
    const std::size_t n = std::min({status.size(), face.size(), point_count()});
    for (std::size_t p = 0; p < n; ++p) {
        ReplayPoint rp = point(static_cast<int>(p));
        status[p] = rp.status;
        face[p] = rp.face;
    }
}

std::span<const int> Replay::State::changed_points() const {
    const auto& m = *r_->impl_;
    if (m.step == 0) return {};
    return std::span<const int>(m.changed.data() + m.changed_offset[m.step - 1],
                                m.changed_offset[m.step] - m.changed_offset[m.step - 1]);
}

// ---- open_run -------------------------------------------------------------------------------

std::optional<std::size_t> step_after_event(const EventLog& log, std::string_view type, std::size_t nth,
                                            std::size_t* count) {
    std::size_t seen = 0, step = 0;
    const int index = event_type_index(type);
    for (const Event& e : log.events()) {
        ++step;
        if (index >= 0 && static_cast<int>(e.index()) == index && ++seen == nth && nth > 0) return step;
    }
    if (count) *count = seen;
    return std::nullopt;
}

Run build_run(std::vector<Vec3> points, int input_dimension, std::string source, const HullOptions& options,
              HullListener* also) {
    Run run;
    run.source = std::move(source);
    run.points = std::move(points);
    run.input_dimension = input_dimension;
    run.options = options;
    run.options.input_dimension = input_dimension;
    struct Tee final : HullListener {
        HullListener *a, *b;
        Tee(HullListener* x, HullListener* y) : a(x), b(y) {}
        void on_event(const Event& e) override { a->on_event(e), b->on_event(e); }
    } tee(&run.log, also);
    QuickHull3D().build(run.points, run.options, also ? static_cast<HullListener*>(&tee) : &run.log);
    return run;
}

Run open_run(const std::string& path, const OpenOptions& options) {
    auto build = [&](std::vector<Vec3> points, int dimension) {
        if (options.before_build) options.before_build(points.size());
        return build_run(std::move(points), dimension, path, options.hull, options.also);
    };
    auto from_trace = [&](Trace t) {
        if (options.rebuild) return build(std::move(t.points), t.input_dimension);
        Run run;
        run.source = path;
        run.from_trace = true;
        run.from_stream = t.from_stream;
        run.points = std::move(t.points);
        run.input_dimension = t.input_dimension;
        run.options = t.options;
        run.writer_version = std::move(t.writer_version);
        run.log = std::move(t.log);
        return run;
    };
    auto from_points = [&](PointSet set) { return build(std::move(set.points), set.dimension); };
    RunInput input = path == "-" && options.stdin_data ? parse_run_input(*options.stdin_data, "<stdin>")
                                                       : read_run_input(path);
    if (auto* trace = std::get_if<Trace>(&input)) return from_trace(std::move(*trace));
    return from_points(std::move(std::get<PointSet>(input)));
}

}  // namespace hullscope
