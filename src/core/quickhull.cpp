// The instrumented 3-D QuickHull.
//
// Structure follows the seed (Randy Gaul, "Convex Hull Generation with Quick Hull") and the
// merging scheme of John Lloyd's QuickHull3D: after each cone is built, new faces are merged with
// neighbours that are coplanar or concave within the tolerance, first judged against the larger
// face (a pair coplanar by its centroids by its corners as well), then against either, so the
// hull stays convex and its faces become true polygons.
//
// Hot-path notes: conflict lists hold point indices (4 bytes a point, where Qhull keeps a
// pointer), filled by a counting sort so that they never regrow; small lists are pooled and keep
// their capacity, big ones give their memory back when they are emptied, so that what the
// builder holds follows the points still outside; nothing is allocated for events unless a
// listener is attached.

#include "hullscope/quickhull.hpp"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <tuple>
#include <type_traits>

#include "farthest_plane.hpp"
#include "mesh_to_hull.hpp"

// The per-point lambdas of distribute() must be inlined into its loops; GCC otherwise calls
// them once a point through a closure, which halves the speed of the hottest loop.
#if defined(__GNUC__)
#define HULLSCOPE_INLINE __attribute__((always_inline))
#else
#define HULLSCOPE_INLINE
#endif

namespace hullscope {

namespace {

// Dirk Gregorius' (GDC 2014) tolerance: the rounding error of a plane distance at this scale.
double tolerance_for_scale(double max_x, double max_y, double max_z) {
    return 3.0 * (max_x + max_y + max_z) * DBL_EPSILON;
}

// Conflict lists and per-point slots live in big blocks (big_memory.hpp). Trivial types only:
// the memory is not initialised.
struct BigBlockDeleter {
    void operator()(void* p) const { free_big_block(p); }
};
template <class T> using BigBuffer = std::unique_ptr<T[], BigBlockDeleter>;

template <class T> BigBuffer<T> allocate_big(std::size_t n) {
    static_assert(std::is_trivial_v<T>);
    return BigBuffer<T>(static_cast<T*>(allocate_big_block(n * sizeof(T), alignof(T))));
}

// A per-point scratch array that keeps its capacity.
template <class T> class Scratch {
public:
    T* reserve(std::size_t n) {  // room for n; the content is not kept
        if (n > capacity_) {
            data_ = allocate_big<T>(n);
            capacity_ = n;
        }
        return data_.get();
    }
    T* data() { return data_.get(); }

private:
    BigBuffer<T> data_;
    std::size_t capacity_ = 0;
};

// A face's outside (or coplanar) points, as input indices: a buffer sized exactly before it is
// filled (see distribute), kept with its capacity in a pool while it is small.
class PointList {
public:
    // Emptied lists keep a buffer up to this many points for the next face; a bigger one is
    // freed, so that the pool's capacity does not ratchet up to the largest lists ever held.
    static constexpr std::size_t kPooledCapacity = 64;

    std::size_t size() const { return size_; }
    bool empty() const { return size_ == 0; }
    int& operator[](std::size_t i) { return data_[i]; }
    const int* begin() const { return data_.get(); }
    const int* end() const { return data_.get() + size_; }
    void clear() { size_ = 0; }
    // Empty, and without its buffer when that is big.
    void release() {
        size_ = 0;
        if (capacity_ > kPooledCapacity) {
            data_.reset();
            capacity_ = 0;
        }
    }
    void start_fill(std::size_t n) {  // drops the content; room for n points
        if (n > capacity_) {
            data_ = allocate_big<int>(n);
            capacity_ = n;
        }
        size_ = 0;
    }
    void push_back(int p) { data_[size_++] = p; }  // within start_fill's n
    // Bulk writing: the caller writes n points from end_for_writing() on, then commits them.
    int* end_for_writing() { return data_.get() + size_; }
    void commit(std::size_t n) { size_ += n; }
    void grow(std::size_t extra) {  // room for `extra` more, keeping the content
        if (size_ + extra <= capacity_) return;
        std::size_t cap = std::max(size_ + extra, 2 * capacity_);
        BigBuffer<int> bigger = allocate_big<int>(cap);
        std::copy(begin(), end(), bigger.get());
        data_ = std::move(bigger);
        capacity_ = cap;
    }
    void append(const PointList& other) {
        grow(other.size_);
        std::copy(other.begin(), other.end(), data_.get() + size_);
        size_ += other.size_;
    }
    void pop_back() { --size_; }
    void truncate(std::size_t n) { size_ = std::min(size_, n); }
    int& back() { return data_[size_ - 1]; }

private:
    BigBuffer<int> data_;
    std::size_t size_ = 0, capacity_ = 0;
};

// Twice a triangle's area along its normal, from the two edges that meet at the vertex opposite
// the longest edge: the cross product of the two shorter edges loses the least precision.
// Built twice where the compiler can dispatch on the CPU: without FMA in the baseline x86-64
// instruction set every std::fma is a call into libm, which made this function 9% of a
// 10^5-point sphere's build. Both clones give the same bits (a fused multiply-add is exactly
// rounded either way; the core is built with -ffp-contract=off, so nothing else is fused).
#if defined(__GNUC__) && defined(__x86_64__) && defined(__linux__)
__attribute__((target_clones("fma", "default")))
#endif
Vec3 triangle_area_vector(const Vec3& a, const Vec3& b, const Vec3& c) {
    const Vec3 edge[3] = {b - a, c - b, a - c};  // ab, bc, ca
    const double lab = length_squared(edge[0]), lbc = length_squared(edge[1]);
    const double lca = length_squared(edge[2]);
    // The longest edge (ties to ab, then bc), picked by arithmetic: which one it is is random,
    // and the branches mispredicted. Its two successors meet at the opposite vertex.
    const int not_ab = !((lab >= lbc) & (lab >= lca));
    const int longest = not_ab * (2 - static_cast<int>(lbc >= lca));
    static constexpr int kNext[3] = {1, 2, 0}, kAfter[3] = {2, 0, 1};
    return accurate_cross(edge[kNext[longest]], edge[kAfter[longest]]);
}

// sum += v, with what that rounded off (exactly, by Knuth's two-sum) added to rounded_off:
// sum + rounded_off is then correct to about an ulp however many terms went in (compensated
// summation). A plain running sum rounds away up to half an ulp of the partial sum at every
// term, which over a face of hundreds of vertices moves its plane by several tolerances.
inline void add_compensated(Vec3& sum, Vec3& rounded_off, const Vec3& v) {
    auto add = [](double& s, double& e, double x) {
        const double t = s + x, x_part = t - s;
        e += (s - (t - x_part)) + (x - x_part);
        s = t;
    };
    add(sum.x, rounded_off.x, v.x), add(sum.y, rounded_off.y, v.y), add(sum.z, rounded_off.z, v.z);
}

struct AccurateSum {
    Vec3 sum, rounded_off;
    void add(const Vec3& v) { add_compensated(sum, rounded_off, v); }
    Vec3 value() const { return sum + rounded_off; }
};

// A triangle's plane, area and centroid.
void triangle_plane(const Vec3& a, const Vec3& b, const Vec3& c, Face& face) {
    const Vec3 n = triangle_area_vector(a, b, c);
    double len = length(n);
    face.area_vector = n;
    face.area = 0.5 * len;
    face.centroid = (a + b + c) * (1.0 / 3.0);
    face.plane.normal = len > 0 ? n * (1.0 / len) : Vec3{};
    face.plane.offset = dot(face.plane.normal, face.centroid);
}

}  // namespace

const char* hull_status_name(HullStatus status) {
    switch (status) {
        case HullStatus::Ok: return "ok";
        case HullStatus::TooFewPoints: return "too_few_points";
        case HullStatus::Invalid: return "invalid";
        case HullStatus::Failed: return "failed";
    }
    return "unknown";
}

double derived_tolerance(std::span<const Vec3> points) {
    double mx = 0, my = 0, mz = 0;
    for (const Vec3& p : points) {
        mx = std::max(mx, std::fabs(p.x));
        my = std::max(my, std::fabs(p.y));
        mz = std::max(mz, std::fabs(p.z));
    }
    return tolerance_for_scale(mx, my, mz);
}

constexpr double kMaxCoordinate = kMaxCoordinateMagnitude, kMinCoordinate = kMinCoordinateMagnitude;

struct QuickHull3D::Impl {
    std::span<const Vec3> pts;
    HullListener* listener = nullptr;
    double eps = 0;
    Vec3 reference;
    HullStatus status = HullStatus::Ok;
    std::string message;
    int dimension = 3;
    int iteration = 0;
    bool finished = false;
    // Lower-dimensional inputs (see polygon_hull and friends): the hull's vertices (the
    // polygon counter-clockwise seen from flat_normal), and what decided the dimension.
    Fallback fallback = Fallback::None;
    std::vector<int> flat;
    Vec3 flat_normal{};
    int dropped_axis = -1;
    double extents[3] = {0, 0, 0};
    double thin_slab_tolerance = 0;  // > 0: the derived tolerance, before a thin slab raised it
    static constexpr double kThinSlab = 32;
    HalfEdgeMesh mesh;
    std::vector<PointList> lists;  // pool, indexed by Face::conflict
    std::vector<int> free_lists;
    int next_face_id = 0;
    // Faces given outside points, in two queues (see pick_face): big lists by farthest
    // distance, small lists last in, first out. Entries go stale when a face dies; they are
    // skipped by checking the id, because slots are reused.
    std::vector<std::tuple<double, int, int>> big;  // (farthest distance, -id, slot), a heap
    std::vector<std::pair<int, int>> small;         // (slot, id), a stack
    int visit_stamp = 0;
    int merges = 0, repairs = 0;
    // Per face slot: what the running sum in Face::area_vector has rounded off. Kept for
    // polygons only (see rounded_off_of), so that making a face costs nothing more.
    std::vector<Vec3> area_rounded_off;

    // Per-iteration scratch, kept to reuse its capacity.
    std::vector<int> visible, stack, new_faces, horizon;  // horizon: half-edges of visible faces
    std::vector<int> horizon_tails;
    std::vector<double> visible_dist;
    std::vector<HorizonEdge> horizon_out;
    std::vector<int> orphans;  // points dropped by a refitted face
    std::vector<int> refit_scratch;
    struct Lifted {
        int face;
        double distance;
        int point;
    };
    std::vector<int> beside, beside_new;
    std::vector<Lifted> lifted;
    static constexpr std::uint8_t kRequeues = 3;
    std::vector<std::uint8_t> requeued;  // per point: times merged away and sorted again
    std::vector<int> vertex_stamp;  // per point, only with a listener (see build_cone)
    int stamp = 0;
    std::vector<int> orphan_lists;       // lists of deleted faces, still to distribute
    std::vector<int> cand_count, cand_best_at;
    std::vector<double> cand_best;
    std::vector<PointList*> cand_list;
    std::vector<int*> cand_out;
    detail::PlaneSet plane_set;  // the candidates' planes, arranged for farthest_plane
    std::vector<int> cand_ids;
    int interior_sink = 0;
    Scratch<int> target;  // per point being distributed: its slot (see distribute)
    PointMoves moves;  // only with a listener
    std::vector<int> ev_removed, ev_polygon, ev_also,
        ev_face_vertices, cone_outer, ev_ids, ev_deleted;

    void to_ids(std::span<const int> slots, std::vector<int>& out) const {
        out.clear();
        for (int f : slots) out.push_back(mesh.faces[f].id);
    }
    int id_of(int slot) const { return slot == kNone ? kNone : mesh.faces[slot].id; }

    // ---- conflict lists -------------------------------------------------------------------

    void release_list(int l) {
        lists[l].release();
        free_lists.push_back(l);
    }
    int acquire_list() {
        if (!free_lists.empty()) {
            int l = free_lists.back();
            free_lists.pop_back();
            return l;
        }
        lists.emplace_back();
        return static_cast<int>(lists.size()) - 1;
    }
    // The face's outside and coplanar points become orphans; the lists themselves are read once
    // more when the points are distributed, and only then returned to the pool.
    void orphan_list(Face& f) {
        if (f.conflict != kNone) orphan_lists.push_back(f.conflict);
        if (f.coplanar != kNone) orphan_lists.push_back(f.coplanar);
        f.conflict = kNone;
        f.coplanar = kNone;
        f.farthest = kNone;
        f.farthest_distance = 0;
    }

    // When f absorbs g in a merge, g's outside points are orphans (they may be above other new
    // faces), while its coplanar points stay coplanar, now to f: a merge moves the plane by
    // less than a tolerance, and sorting them all again at every merge would make inputs with
    // many points on flat sides quadratic. (As in Qhull, they are sorted again only when their
    // face is deleted or refitted, and tried against new faces beside it at a small sine: see
    // recheck_coplanar_beside_cone.)
    void absorb_lists(int f, Face& g) {
        Face& keep = mesh.faces[f];
        int from = g.coplanar;
        g.coplanar = kNone;
        orphan_list(g);
        if (from == kNone) return;
        if (keep.coplanar == kNone) { keep.coplanar = from; return; }
        if (lists[from].size() > lists[keep.coplanar].size()) std::swap(from, keep.coplanar);
        lists[keep.coplanar].append(lists[from]);
        release_list(from);
    }

    // Distributes points to the candidate faces. A point more than the tolerance above some face
    // goes to the conflict list of the face it is farthest above; a point within the tolerance
    // of its nearest plane is coplanar and kept in that face's coplanar list, to be looked at
    // again if the face is deleted or refitted (merges move planes by up to a tolerance, and
    // would otherwise leave such points outside) or a new face is made beside it at a small
    // sine; any other point is interior, for good.
    // Two passes, a counting sort: the first finds each point's list, the second copies it
    // into a list sized exactly, so lists never regrow. visit(fn, ahead) calls fn(index) for
    // every point, in the same order both times; ahead is nullptr in the second pass, and in the
    // first a function that visit may call on points some way further on (it prefetches their
    // coordinates).
    template <class Visit>
    void distribute(Visit&& visit, std::size_t expected, std::span<const int> candidates) {
        const int k = static_cast<int>(candidates.size());
        // Slots: [0, k) conflict lists, [k, 2k) coplanar lists, [2k, 3k) interior (counted
        // but never stored), so that every point has a slot and the loop needs no branch.
        cand_count.assign(3 * k, 0);
        cand_best.assign(k, -1.0);
        cand_best_at.assign(3 * k, -1);  // the coplanar and interior slots' stay -1
        plane_set.resize(k);
        for (int j = 0; j < k; ++j) plane_set.set(j, mesh.faces[candidates[j]].plane);
        // Everything the loops touch in locals: they make no calls, so nothing has to be
        // reloaded from memory a point.
        int* const slots = target.reserve(expected);
        int* slot_of = slots;
        int point_number = 0;
        int* count = cand_count.data();
        double* farthest = cand_best.data();
        int* farthest_at = cand_best_at.data();  // first the point's number, then its place
        const detail::PlaneSet& planes = plane_set;
        const double tol = eps;
        const Vec3* at = pts.data();
        // kPlanes > 0 fixes the number of candidates at compile time, so the plane loop unrolls.
        auto first_pass = [&]<int kPlanes>() {
        visit([&](int p) HULLSCOPE_INLINE {
            // Whether a point is outside is random too, so the slot is arithmetic.
            const Vec3 q = at[p];
            const auto [best, best_j] = detail::farthest_plane<kPlanes>(planes, q.x, q.y, q.z);
            const bool outside = best > tol;
            const int slot = best_j + k * (static_cast<int>(best <= tol) + static_cast<int>(best <= -tol));
            if (outside & (best > farthest[best_j])) {  // rare once a far point is found
                farthest[best_j] = best;
                farthest_at[best_j] = point_number;
            }
            ++point_number;
            *slot_of++ = slot;
        }, [&](int p) HULLSCOPE_INLINE { __builtin_prefetch(at + p); });
        };
        // Cones of up to eight faces (most of them) get a loop unrolled for their size.
        switch (k) {
            case 3: first_pass.template operator()<3>(); break;
            case 4: first_pass.template operator()<4>(); break;
            case 5: first_pass.template operator()<5>(); break;
            case 6: first_pass.template operator()<6>(); break;
            case 7: first_pass.template operator()<7>(); break;
            case 8: first_pass.template operator()<8>(); break;
            default: first_pass.template operator()<0>(); break;
        }
        // The counts, in a pass of their own: counting in the first pass made each point's
        // increment wait on the store of an earlier point whose coordinates came later from
        // memory, and the loop ran a third slower. The farthest point's number becomes its
        // place in its list on the way (a number is never below a place, so never met again).
        for (int i = 0; i < point_number; ++i) {
            const int slot = slots[i];
            if (farthest_at[slot] == i) farthest_at[slot] = count[slot];
            ++count[slot];
        }
        cand_list.assign(2 * k, nullptr);
        for (int j = 0; j < k; ++j) {
            Face& f = mesh.faces[candidates[j]];
            if (cand_count[j] > 0) {
                // A face refitted during this iteration's merges may hold outside points
                // already: the new ones are appended.
                if (f.conflict == kNone) {
                    f.conflict = acquire_list();
                    f.farthest = kNone;
                }
                const int base = static_cast<int>(lists[f.conflict].size());
                if (f.farthest == kNone || cand_best[j] > f.farthest_distance) {
                    f.farthest = base + cand_best_at[j];
                    f.farthest_distance = cand_best[j];
                }
                queue_face(candidates[j], cand_count[j]);
            }
            if (cand_count[k + j] > 0 && f.coplanar == kNone) f.coplanar = acquire_list();
        }
        // Interior slots all write to one scratch point, which does not advance.
        cand_out.assign(3 * k, &interior_sink);
        for (int j = 0; j < k; ++j) {  // pointers only once the pool has stopped growing
            const Face& f = mesh.faces[candidates[j]];
            if (cand_count[j] > 0) {
                cand_list[j] = &lists[f.conflict];
                cand_list[j]->grow(cand_count[j]);
            }
            if (cand_count[k + j] > 0) {  // may hold points inherited in merges
                cand_list[k + j] = &lists[f.coplanar];
                cand_list[k + j]->grow(cand_count[k + j]);
            }
        }
        for (int slot = 0; slot < 2 * k; ++slot)
            if (cand_list[slot]) cand_out[slot] = cand_list[slot]->end_for_writing();
        // Second pass: copy each point to its list. With a listener, the replay's moves are
        // written in the same pass, in the order the points came, again without a branch on
        // where each point went (the moves are sized from the counts first).
        int* index_out[3] = {nullptr, nullptr, nullptr};  // outside, coplanar, interior
        int* face_out[3] = {nullptr, nullptr, nullptr};   // interior: a sink that does not advance
        int face_sink = 0;
        if (listener) {
            std::size_t class_count[3] = {0, 0, 0};
            for (int slot = 0; slot < 3 * k; ++slot) class_count[slot / k] += cand_count[slot];
            const std::size_t a0 = moves.assigned.size(), c0 = moves.coplanar.size();
            const std::size_t d0 = moves.discarded.size();
            moves.assigned.resize(a0 + class_count[0]);
            moves.assigned_to.resize(a0 + class_count[0]);
            moves.coplanar.resize(c0 + class_count[1]);
            moves.coplanar_to.resize(c0 + class_count[1]);
            moves.discarded.resize(d0 + class_count[2]);
            index_out[0] = moves.assigned.data() + a0;
            index_out[1] = moves.coplanar.data() + c0;
            index_out[2] = moves.discarded.data() + d0;
            face_out[0] = moves.assigned_to.data() + a0;
            face_out[1] = moves.coplanar_to.data() + c0;
            face_out[2] = &face_sink;
            cand_ids.resize(k);
            for (int j = 0; j < k; ++j) cand_ids[j] = mesh.faces[candidates[j]].id;
        }
        const int* t = target.data();
        int** out = cand_out.data();
        const int* ids = cand_ids.data();
        auto second_pass = [&]<bool kRecording>() {
            visit([&](int p) HULLSCOPE_INLINE {
                const int slot = *t++;
                *out[slot] = p;
                out[slot] += slot < 2 * k;  // interior points stay on the sink
                if constexpr (kRecording) {
                    const int cls = static_cast<int>(slot >= k) + static_cast<int>(slot >= 2 * k);
                    *index_out[cls]++ = p;
                    *face_out[cls] = ids[slot - cls * k];
                    face_out[cls] += cls < 2;
                }
            }, nullptr);
        };
        if (listener) second_pass.template operator()<true>();
        else second_pass.template operator()<false>();
        for (int slot = 0; slot < 2 * k; ++slot)
            if (cand_list[slot]) cand_list[slot]->commit(cand_count[slot]);
        emit_assignment();
    }

    // ---- mesh -----------------------------------------------------------------------------

    // A face from a closed loop of points; twins are left unset.
    int add_face(std::span<const int> loop) {
        int f = mesh.new_face();
        mesh.faces[f].id = next_face_id++;
        int first = kNone, prev = kNone;
        for (int v : loop) {
            int e = mesh.new_edge();
            mesh.edges[e].vert = v;
            mesh.edges[e].face = f;
            if (prev == kNone) first = e;
            else { mesh.edges[prev].next = e; mesh.edges[e].prev = prev; }
            prev = e;
        }
        mesh.edges[prev].next = first;
        mesh.edges[first].prev = prev;
        Face& face = mesh.faces[f];
        face.edge = first;
        face.created = iteration;
        return f;
    }

    void compute_plane(int f) {
        Face& face = mesh.faces[f];
        int e0 = face.edge;
        int e1 = mesh.edges[e0].next, e2 = mesh.edges[e1].next;
        if (mesh.edges[e2].next == e0) {
            triangle_plane(pts[mesh.edges[e0].vert], pts[mesh.edges[e1].vert],
                           pts[mesh.edges[e2].vert], face);
            return;
        }
        // A polygon made by merging: its area vector is the sum of its parts' (kept by merge()),
        // which is Newell's vector of the polygon, but summed from triangles whose normals were
        // computed accurately. Newell's sum over the polygon itself loses all precision on a
        // sliver between two pairs of near-duplicate points. That sum and the vertices' (for
        // the centroid) are compensated.
        AccurateSum sum;
        int n = 0, e = e0;
        do { sum.add(pts[mesh.edges[e].vert]); ++n; e = mesh.edges[e].next; } while (e != e0);
        const Vec3 c = sum.value() * (1.0 / n);
        const Vec3 area_vector = face.area_vector + area_rounded_off[f];
        const double len = length(area_vector);
        face.area = 0.5 * len;
        face.centroid = c;
        face.plane.normal = len > 0 ? area_vector * (1.0 / len) : Vec3{};
        face.plane.offset = dot(face.plane.normal, c);
    }

    // What face f's area sum has rounded off. Every face is made a triangle, whose area vector
    // is one cross product with nothing kept, and only merge() gives a face more corners.
    Vec3 rounded_off_of(int f) const {
        const int e = mesh.faces[f].edge;
        const bool triangle = mesh.edges[mesh.edges[mesh.edges[e].next].next].next == e;
        return triangle ? Vec3{} : area_rounded_off[f];
    }

    // Adds a part's area vector (a face being absorbed, or a triangle cut off) to f's.
    void add_area(int f, const Vec3& part, const Vec3& part_rounded_off) {
        add_compensated(mesh.faces[f].area_vector, area_rounded_off[f], part);
        area_rounded_off[f] += part_rounded_off;
    }

    void fail(const std::string& why) {
        status = HullStatus::Failed;
        message = "the hull could not be kept consistent at iteration " +
                  std::to_string(iteration) + ": " + why;
        finished = true;
    }

    // ---- start: checks, tolerance, initial simplex ----------------------------------------

    HullStatus start(std::span<const Vec3> points, const HullOptions& options, HullListener* l) {
        reset();
        pts = points;
        listener = l;
        const int n = static_cast<int>(points.size());
        // Indices are ints: a hull of n points has up to 6n half-edge slots and face ids.
        if (points.size() > static_cast<std::size_t>(INT32_MAX / 8)) {
            return refuse(HullStatus::Invalid, 3,
                              "too many points (the limit is " + std::to_string(INT32_MAX / 8) + ")");
        }
        if (n == 0) return refuse(HullStatus::TooFewPoints, -1, "the input has no points");
        // Fewer than four points still go through the tests below, which find their dimension.
        // One pass: extreme points on the axes (whose values also give the scale for the
        // tolerance) and finiteness, summed as x - x, which is NaN only for NaN or infinity.
        int ext[6] = {0, 0, 0, 0, 0, 0};  // min x, max x, min y, max y, min z, max z
        double lo_x = points[0].x, hi_x = lo_x, lo_y = points[0].y, hi_y = lo_y;
        double lo_z = points[0].z, hi_z = lo_z, finite = 0;
        for (int i = 0; i < n; ++i) {
            const Vec3 p = points[i];
            finite += (p.x - p.x) + (p.y - p.y) + (p.z - p.z);
            if (p.x < lo_x) { lo_x = p.x; ext[0] = i; }
            if (p.x > hi_x) { hi_x = p.x; ext[1] = i; }
            if (p.y < lo_y) { lo_y = p.y; ext[2] = i; }
            if (p.y > hi_y) { hi_y = p.y; ext[3] = i; }
            if (p.z < lo_z) { lo_z = p.z; ext[4] = i; }
            if (p.z > hi_z) { hi_z = p.z; ext[5] = i; }
        }
        if (finite != 0) {  // NaN: name the first offending point
            int bad = 0;
            while (std::isfinite(points[bad].x) && std::isfinite(points[bad].y) &&
                   std::isfinite(points[bad].z))
                ++bad;
            return refuse(HullStatus::Invalid, 3,
                              "point " + std::to_string(bad) + " has a coordinate that is not "
                              "finite (NaN or infinity)");
        }
        // hi first: at an all-zero axis std::max keeps it, +0, not -lo's -0 ("tolerance":-0.0).
        const double mx = std::max(hi_x, -lo_x), my = std::max(hi_y, -lo_y);
        const double mz = std::max(hi_z, -lo_z);
        // Plane normals are cross products whose squared lengths go as the fourth power of the
        // coordinates: beyond this range they overflow or vanish in double precision.
        const double scale = std::max({mx, my, mz});
        if (scale > kMaxCoordinate || (scale > 0 && scale < kMinCoordinate)) {
            char buf[160];
            std::snprintf(buf, sizeof buf,
                          "the largest coordinate magnitude is %.3g, outside the supported range "
                          "%.0e to %.0e (the squares of areas would overflow or underflow)",
                          scale, kMinCoordinate, kMaxCoordinate);
            return refuse(HullStatus::Invalid, 3, buf);
        }
        eps = options.tolerance > 0 ? options.tolerance : tolerance_for_scale(mx, my, mz);

        // The farthest pair among the extreme points.
        int a = ext[0], b = ext[1];
        double best = -1;
        for (int i = 0; i < 6; ++i)
            for (int j = i + 1; j < 6; ++j) {
                double d = length_squared(points[ext[i]] - points[ext[j]]);
                if (d > best) { best = d; a = ext[i]; b = ext[j]; }
            }
        double pair_distance = std::sqrt(best);
        extents[0] = pair_distance;
        if (pair_distance <= eps) {
            const int pair[2] = {a, b};
            return point_hull(pair, options.input_dimension);
        }
        // The point farthest from the line a-b.
        Vec3 pa = points[a], ab = points[b] - pa;
        int c = -1;
        best = -1;
        for (int i = 0; i < n; ++i) {
            double d = length_squared(cross(points[i] - pa, ab));
            if (d > best) { best = d; c = i; }
        }
        double line_distance = std::sqrt(best) / pair_distance;
        extents[1] = line_distance;
        if (line_distance <= eps) return segment_hull(a, b, c, options.input_dimension);
        // The point farthest from the plane a-b-c, whose normal comes from the two shorter edges
        // of the triangle: a and b are the farthest pair, so ab is nearly its longest edge, and
        // on a needle (c near a) the cross product of ab and ac lost all precision; b, a
        // vertex, was then 1e-2 off the plane and chosen as the fourth point (tests/data/fuzz).
        const Vec3 area = triangle_area_vector(pa, points[b], points[c]);  // divided, so an axis comes out exactly 1
        const double area_length = length(area);
        const Vec3 normal{area.x / area_length, area.y / area_length, area.z / area_length};
        int d = -1;
        double signed_best = 0;
        best = -1;
        for (int i = 0; i < n; ++i) {
            double s = dot(normal, points[i] - pa);
            if (std::fabs(s) > best) { best = std::fabs(s); signed_best = s; d = i; }
        }
        double plane_distance = best;
        extents[2] = plane_distance;
        const int simplex[4] = {a, b, c, d};
        if (plane_distance <= eps) return polygon_hull(simplex, normal, options.input_dimension);
        // A slab only a few tolerances thick has no reliable 3-D hull: its side faces are a few
        // tolerances tall, and chains of coplanar merges tilt the big faces until points end up
        // tens of tolerances outside, or the mesh cannot be kept consistent (Qhull fails on the
        // same inputs). With a derived tolerance such a slab is taken as flat and the tolerance
        // raised to its thickness, which the message and the summary report.
        if (options.tolerance <= 0 && plane_distance <= kThinSlab * eps) {
            thin_slab_tolerance = eps;
            eps = plane_distance;
            return polygon_hull(simplex, normal, options.input_dimension);
        }
        if (listener) {
            DimensionEvent ev = dimension_event(3, Fallback::None, simplex, options.input_dimension);
            listener->on_event(ev);
        }
        dimension = 3;
        reference = (points[a] + points[b] + points[c] + points[d]) * 0.25;

        // The base faces away from d; each side face holds the reverse of a base edge.
        int base[3] = {a, b, c};
        if (signed_best > 0) std::swap(base[1], base[2]);
        const int tris[4][3] = {{base[0], base[1], base[2]},
                                {base[1], base[0], d},
                                {base[2], base[1], d},
                                {base[0], base[2], d}};
        mesh.edges.reserve(64);
        mesh.faces.reserve(64);
        for (const auto& t : tris) compute_plane(add_face(t));
        for (int e = 0; e < 12; ++e)  // pair twins: the edge with swapped ends
            for (int t = 0; t < 12; ++t)
                if (mesh.tail(e) == mesh.head(t) && mesh.head(e) == mesh.tail(t))
                    mesh.edges[e].twin = t;

        if (listener) {
            const int face_ids[4] = {0, 1, 2, 3};
            int verts[12];
            for (int f = 0; f < 4; ++f)
                for (int k = 0; k < 3; ++k) verts[3 * f + k] = tris[f][k];
            InitialSimplexEvent ev;
            ev.points = simplex;
            ev.pair_distance = pair_distance;
            ev.line_distance = line_distance;
            ev.plane_distance = plane_distance;
            ev.faces = face_ids;
            ev.face_vertices = verts;
            ev.tolerance = eps;
            listener->on_event(ev);
        }

        // Every other point goes to the face it is farthest above, or is inside the simplex.
        const int simplex_faces[4] = {0, 1, 2, 3};
        distribute([&](auto&& fn, auto&&) HULLSCOPE_INLINE {  // in order: nothing to prefetch
            for (int i = 0; i < n; ++i)
                if (i != a && i != b && i != c && i != d) fn(i);
        }, n - 4, simplex_faces);
        return status;
    }

    // Forgets the previous run but keeps the capacity of the big buffers (the conflict-list
    // pool, the mesh, the per-point slots, the recorded moves): a caller building many hulls
    // with one QuickHull3D then stops paying the kernel for fresh pages on every build (page
    // faults were about 15% of perf's samples of a repeated 10^6-point cube build). Lists come
    // back out of the pool in the order a fresh run takes.
    void reset() {
        std::vector<PointList> pool = std::move(lists);
        HalfEdgeMesh kept_mesh = std::move(mesh);
        Scratch<int> kept_target = std::move(target);
        PointMoves kept_moves = std::move(moves);
        *this = Impl{};
        moves = std::move(kept_moves);
        lists = std::move(pool);
        for (PointList& l : lists) l.clear();
        for (int l = static_cast<int>(lists.size()) - 1; l >= 0; --l) free_lists.push_back(l);
        mesh = std::move(kept_mesh);
        mesh.clear();
        target = std::move(kept_target);
    }

    // No hull at all: no points, non-finite or out-of-range coordinates.
    HullStatus refuse(HullStatus s, int dim, std::string why) {
        status = s;
        dimension = dim;
        message = std::move(why);
        finished = true;
        return status;
    }

    // ---- inputs of lower dimension ----------------------------------------------------------

    DimensionEvent dimension_event(int dim, Fallback fb, std::span<const int> extremes,
                                   int input_dimension) const {
        DimensionEvent ev;
        ev.dimension = dim;
        ev.input_dimension = input_dimension;
        ev.fallback = fb;
        ev.points = extremes;
        ev.pair_distance = extents[0];
        ev.line_distance = extents[1];
        ev.plane_distance = extents[2];
        ev.tolerance = eps;
        ev.dropped_axis = dropped_axis;
        ev.normal = flat_normal;
        return ev;
    }

    // Ends a run without a mesh: the hull is `flat` (its vertices), the message one sentence.
    HullStatus fall_back(int dim, Fallback fb, std::span<const int> extremes, int input_dimension,
                         std::string why) {
        dimension = dim;
        fallback = fb;
        message = std::move(why);
        finished = true;
        if (listener) {
            listener->on_event(dimension_event(dim, fb, extremes, input_dimension));
            DoneEvent done;
            done.vertices = static_cast<int>(flat.size());
            done.tolerance = eps;
            listener->on_event(done);
        }
        return status;
    }

    static std::string num(double v) {
        char buf[32];
        std::snprintf(buf, sizeof buf, "%.3g", v);
        return buf;
    }

    // All points within the tolerance of point a: a is the hull.
    HullStatus point_hull(std::span<const int> pair, int input_dimension) {
        flat = {pair[0]};
        return fall_back(0, Fallback::Point, pair, input_dimension,
                         "the points coincide within the tolerance (the farthest extreme points are " +
                             num(extents[0]) + " apart, tolerance " + num(eps) +
                             "): their hull is the single point " + std::to_string(pair[0]));
    }

    // All points within the tolerance of the line a-b (c is the farthest from it): the hull is
    // the two points farthest apart along it, which then also name the pair in the event.
    HullStatus segment_hull(int a, int b, int c, int input_dimension) {
        const Vec3 pa = pts[a], dir = pts[b] - pa;
        int lo = a, hi = b;
        double tlo = 0, thi = dot(dir, dir);
        for (std::size_t i = 0; i < pts.size(); ++i) {
            const double t = dot(dir, pts[i] - pa);
            if (t < tlo) { tlo = t; lo = static_cast<int>(i); }
            if (t > thi) { thi = t; hi = static_cast<int>(i); }
        }
        extents[0] = length(pts[hi] - pts[lo]);
        flat = {std::min(lo, hi), std::max(lo, hi)};
        const int extremes[3] = {lo, hi, c};
        return fall_back(1, Fallback::Segment, extremes, input_dimension,
                         "the points are collinear within the tolerance (the farthest is " +
                             num(extents[1]) + " from the line, tolerance " + num(eps) +
                             "): their hull is the segment from point " + std::to_string(lo) +
                             " to point " + std::to_string(hi) + raised_tolerance_note());
    }

    // What every message of a thin slab's hull adds: the tolerance it was built with is not
    // the one derived from the data, and why.
    std::string raised_tolerance_note() const {
        if (thin_slab_tolerance <= 0) return "";
        return "; the tolerance was raised from " + num(thin_slab_tolerance) + " (derived from the "
               "coordinates) to " + num(eps) + ", the points' distance from a plane, since a slab less "
               "than " + num(kThinSlab) + " tolerances thick has no reliable 3-D hull (give --eps to "
               "insist on 3-D)";
    }

    // All points within the tolerance of the plane: their 2-D hull, computed on the coordinate
    // plane the normal is most nearly along (the projection is then one-to-one and exact).
    HullStatus polygon_hull(std::span<const int> simplex, Vec3 normal, int input_dimension) {
        const double nx = std::fabs(normal.x), ny = std::fabs(normal.y), nz = std::fabs(normal.z);
        dropped_axis = nz >= nx && nz >= ny ? 2 : ny >= nx ? 1 : 0;
        flat_normal = component(normal, dropped_axis) < 0 ? normal * -1.0 : normal;
        const Fallback fb = input_dimension == 2 && thin_slab_tolerance == 0 ? Fallback::None
                                                                            : Fallback::Polygon;
        DimensionEvent first = dimension_event(2, fb, simplex, input_dimension);
        Polygon2D poly = QuickHull2D{}.build(pts, dropped_axis, eps, listener, &first);
        if (!poly.ok) {  // collinear after all, within the tolerance of the projection
            dropped_axis = -1;
            flat_normal = Vec3{};
            extents[1] = poly.line_distance;
            extents[2] = 0;
            return segment_hull(simplex[0], simplex[1], simplex[2], input_dimension);
        }
        dimension = 2;
        fallback = fb;
        flat = std::move(poly.vertices);
        iteration = poly.iterations;
        merges = poly.merges;
        finished = true;
        if (thin_slab_tolerance > 0)
            message = "the points lie within " + num(extents[2]) + " of a plane: their hull is a flat "
                      "polygon of " + std::to_string(flat.size()) + " vertices in that plane" +
                      raised_tolerance_note();
        else if (fb == Fallback::Polygon)
            message = "the points are coplanar within the tolerance (the farthest is " +
                      num(extents[2]) + " from the plane, tolerance " + num(eps) +
                      "): their hull is a flat polygon of " + std::to_string(flat.size()) +
                      " vertices in that plane";
        return status;
    }

    void emit_assignment() {
        if (listener) moves.emit(*listener, iteration);
    }

    // ---- one iteration ----------------------------------------------------------------------

    bool step() {
        if (finished) return false;
        const int start_face = pick_face();
        if (start_face == kNone) {
            finish();
            return false;
        }
        ++iteration;
        Face& sf = mesh.faces[start_face];
        auto& slist = lists[sf.conflict];
        const int ep = slist[sf.farthest];
        const double ep_distance = sf.farthest_distance;
        slist[sf.farthest] = slist.back();
        slist.pop_back();
        const Vec3 apex = pts[ep];
        if (listener) {
            ExtremePointEvent ev;
            ev.iteration = iteration;
            ev.face = sf.id;
            ev.point = ep;
            ev.distance = ep_distance;
            listener->on_event(ev);
        }

        find_visible(start_face, apex);
        if (!find_horizon(apex)) return false;
        build_cone(ep, apex);
        repair_inverted();
        merge_new_faces();
        if (finished) return false;
        reassign_orphans();
        recheck_coplanar_beside_cone();
        return true;
    }

    // Faces with many outside points are served first, the farthest point first: early
    // extreme points cut away the most interior points. The rest, last in first out: the face
    // just made is next to the work just done, so the mesh stays hot in cache.
    static constexpr std::size_t kBigList = 256;

    void queue_face(int slot, std::size_t points) {
        const Face& f = mesh.faces[slot];
        if (points >= kBigList) {
            big.emplace_back(f.farthest_distance, -f.id, slot);
            std::push_heap(big.begin(), big.end());
        } else {
            small.emplace_back(slot, f.id);
        }
    }

    bool has_points(int slot, int id) const {
        const Face& f = mesh.faces[slot];
        return f.id == id && f.state == FaceState::Live && f.conflict != kNone &&
               !lists[f.conflict].empty();
    }

    int pick_face() {
        while (!big.empty()) {
            auto [distance, neg_id, slot] = big.front();
            if (has_points(slot, -neg_id)) return slot;
            std::pop_heap(big.begin(), big.end());
            big.pop_back();
        }
        while (!small.empty()) {
            auto [slot, id] = small.back();
            if (has_points(slot, id)) return slot;
            small.pop_back();
        }
        return kNone;
    }

    // Depth-first walk from the start face over faces that see the point.
    void find_visible(int start_face, Vec3 p) {
        visible.clear();
        visible_dist.clear();
        ++visit_stamp;
        mesh.faces[start_face].visit = visit_stamp;
        mesh.faces[start_face].state = FaceState::Visible;
        stack.clear();
        stack.push_back(start_face);
        visible_dist.push_back(mesh.faces[start_face].plane.distance(p));
        visible.push_back(start_face);
        while (!stack.empty()) {
            int f = stack.back();
            stack.pop_back();
            int e0 = mesh.faces[f].edge, e = e0;
            do {
                int g = mesh.twin_face(e);
                Face& gf = mesh.faces[g];
                if (gf.visit != visit_stamp) {
                    gf.visit = visit_stamp;
                    double d = gf.plane.distance(p);
                    if (d > eps) {
                        gf.state = FaceState::Visible;
                        visible.push_back(g);
                        visible_dist.push_back(d);
                        stack.push_back(g);
                    }
                }
                e = mesh.edges[e].next;
            } while (e != e0);
        }
        if (listener) {
            VisibleFacesEvent ev;
            ev.iteration = iteration;
            to_ids(visible, ev_ids);
            ev.faces = ev_ids;
            ev.distances = visible_dist;
            listener->on_event(ev);
        }
    }

    // The boundary of the visible region as one loop, in the visible faces' edge direction.
    // p: the extreme point, whose distances above the faces across are reported to a listener.
    bool find_horizon(Vec3 p) {
        horizon.clear();
        int first = kNone, boundary = 0;
        for (int f : visible) {
            int e0 = mesh.faces[f].edge, e = e0;
            do {
                const int across = mesh.twin_face(e);
                if (mesh.faces[across].state != FaceState::Visible) {
                    if (first == kNone) first = e;
                    ++boundary;
                    // The cone's planes read this point soon, and the merge test the face
                    // across (its centroid and area, in its second cache line); on a large hull
                    // both are far apart in memory (the misses were a fifth of step() on a sphere).
                    __builtin_prefetch(&pts[mesh.tail(e)]);
                    __builtin_prefetch(&mesh.faces[across].centroid);
                }
                e = mesh.edges[e].next;
            } while (e != e0);
        }
        if (first == kNone) {
            fail("every face sees the extreme point");
            return false;
        }
        int e = first;
        do {
            horizon.push_back(e);
            if (static_cast<int>(horizon.size()) > boundary) break;
            // The next boundary edge leaves this edge's head: turn through visible faces.
            int c = mesh.edges[e].next;
            while (mesh.faces[mesh.twin_face(c)].state == FaceState::Visible)
                c = mesh.edges[mesh.edges[c].twin].next;
            e = c;
        } while (e != first);
        if (static_cast<int>(horizon.size()) != boundary || !horizon_is_simple()) {
            fail("the faces that see the extreme point do not form a disc (the horizon has " +
                 std::to_string(boundary) + " edges but its loop " +
                 std::to_string(horizon.size()) + ")");
            return false;
        }
        shallow_horizon = false;
        for (int h : horizon)
            shallow_horizon = shallow_horizon || shallow(mesh.edges[h].face, mesh.twin_face(h));
        if (listener) {
            horizon_out.clear();
            for (int h : horizon) {
                // The walk's test again, the same arithmetic on the same plane: the same bits
                // (the core is built with -ffp-contract=off, so neither call is fused differently).
                const int across = mesh.twin_face(h);
                horizon_out.push_back({mesh.tail(h), mesh.head(h), id_of(mesh.edges[h].face), id_of(across),
                                       mesh.faces[across].plane.distance(p)});
            }
            HorizonEvent ev;
            ev.iteration = iteration;
            ev.edges = horizon_out;
            listener->on_event(ev);
        }
        return true;
    }

    // No vertex twice on the loop: a pinched horizon would give the cone a non-manifold apex.
    bool horizon_is_simple() {
        const std::size_t h = horizon.size();
        if (h <= 16) {  // most horizons: every pair, cheaper than sorting
            int tails[16];
            for (std::size_t i = 0; i < h; ++i) tails[i] = mesh.tail(horizon[i]);
            bool repeated = false;
            for (std::size_t i = 0; i < h; ++i)
                for (std::size_t j = i + 1; j < h; ++j) repeated |= tails[i] == tails[j];
            return !repeated;
        }
        horizon_tails.clear();
        for (int edge : horizon) horizon_tails.push_back(mesh.tail(edge));
        std::sort(horizon_tails.begin(), horizon_tails.end());
        return std::adjacent_find(horizon_tails.begin(), horizon_tails.end()) == horizon_tails.end();
    }

    // Deletes the visible faces and joins each horizon edge to the extreme point.
    void build_cone(int ep, Vec3 apex) {
        ev_removed.clear();
        if (listener) {
            // Vertices of the visible region that are not on the horizon leave the hull. A
            // per-point stamp marks the horizon, then each removed vertex once.
            if (vertex_stamp.empty()) vertex_stamp.assign(pts.size(), 0);
            const int on_horizon = ++stamp, taken = ++stamp;
            for (int h : horizon) vertex_stamp[mesh.tail(h)] = on_horizon;
            for (int f : visible) {
                int e0 = mesh.faces[f].edge, e = e0;
                do {
                    int v = mesh.edges[e].vert;
                    if (vertex_stamp[v] != on_horizon && vertex_stamp[v] != taken) {
                        vertex_stamp[v] = taken;
                        ev_removed.push_back(v);
                    }
                    e = mesh.edges[e].next;
                } while (e != e0);
            }
            std::sort(ev_removed.begin(), ev_removed.end());
        }
        // Remember each horizon edge's ends and the edge across it before freeing.
        const int h = static_cast<int>(horizon.size());
        cone_outer.resize(3 * h);
        for (int i = 0; i < h; ++i) {
            int e = horizon[i];
            cone_outer[3 * i] = mesh.tail(e);
            cone_outer[3 * i + 1] = mesh.head(e);
            cone_outer[3 * i + 2] = mesh.edges[e].twin;
        }
        for (int f : visible) {
            Face& face = mesh.faces[f];
            orphan_list(face);
            int e0 = face.edge, e = e0;
            do {
                int next = mesh.edges[e].next;
                mesh.free_edge(e);
                e = next;
            } while (e != e0);
            face.edge = kNone;
        }
        if (listener) to_ids(visible, ev_deleted);
        for (int f : visible) mesh.free_faces.push_back(f);
        new_faces.clear();
        for (int i = 0; i < h; ++i) {
            const int tri[3] = {cone_outer[3 * i], cone_outer[3 * i + 1], ep};
            int f = add_face(tri);
            int e = mesh.faces[f].edge;
            int outer = cone_outer[3 * i + 2];
            mesh.edges[e].twin = outer;
            mesh.edges[outer].twin = e;
            triangle_plane(pts[tri[0]], pts[tri[1]], apex, mesh.faces[f]);
            new_faces.push_back(f);
        }
        for (int i = 0; i < h; ++i) {  // face i's edge head->apex is face i+1's apex->tail
            int ei = mesh.edges[mesh.faces[new_faces[i]].edge].next;
            int ej = mesh.edges[mesh.edges[mesh.faces[new_faces[(i + 1) % h]].edge].next].next;
            mesh.edges[ei].twin = ej;
            mesh.edges[ej].twin = ei;
        }
        if (listener) {
            ev_face_vertices.clear();
            for (int i = 0; i < h; ++i) {
                ev_face_vertices.push_back(cone_outer[3 * i]);
                ev_face_vertices.push_back(cone_outer[3 * i + 1]);
                ev_face_vertices.push_back(ep);
            }
            NewFacesEvent ev;
            ev.iteration = iteration;
            ev.apex = ep;
            to_ids(new_faces, ev_ids);
            ev.faces = ev_ids;
            ev.face_vertices = ev_face_vertices;
            ev.deleted_faces = ev_deleted;
            ev.removed_vertices = ev_removed;
            listener->on_event(ev);
        }
    }

    // A new face whose normal does not point away from the interior reference point, or that
    // is flat within tolerance (its height over its longest edge), has no trustworthy plane. It
    // is merged across its longest edge: into the old face when the apex lies on the horizon
    // edge's line, into the next cone face when the horizon edge itself is tiny (an apex next to
    // a near-duplicate of a horizon vertex).
    void repair_inverted() {
        for (int f : new_faces) {
            Face& face = mesh.faces[f];
            if (face.state != FaceState::Live) continue;
            int longest = face.edge;
            // Compared squared: one square root a face, not one an edge, and two lengths whose
            // roots round to the same double are still told apart.
            double longest_squared = 0;
            int e = face.edge;
            do {
                double squared = length_squared(pts[mesh.head(e)] - pts[mesh.tail(e)]);
                if (squared > longest_squared) { longest_squared = squared; longest = e; }
                e = mesh.edges[e].next;
            } while (e != face.edge);
            const double longest_length = std::sqrt(longest_squared);
            double height = longest_length > 0 ? 2 * face.area / longest_length : 0;
            double ref_distance = face.plane.distance(reference);
            if (ref_distance < 0 && height > eps) continue;
            if (listener) {
                InvertedFaceEvent ev;
                ev.iteration = iteration;
                ev.face = face.id;
                ev.reference_distance = ref_distance;
                ev.area = face.area;
                ev.neighbor = id_of(mesh.twin_face(longest));
                listener->on_event(ev);
            }
            ++repairs;
            if (!merge(f, longest, MergeReason::Inverted, ref_distance) && !finished)
                fail("inverted face " + std::to_string(face.id) +
                     " cannot be merged across its longest edge");
            if (finished) return;
        }
    }

    enum class MergeTest { AgainstLarger, Either };

    void merge_new_faces() {
        for (int f : new_faces)
            while (mesh.faces[f].state == FaceState::Live && merge_adjacent(f, MergeTest::AgainstLarger))
                if (finished) return;
        for (int f : new_faces) {
            if (mesh.faces[f].state != FaceState::Live || !mesh.faces[f].flagged) continue;
            while (mesh.faces[f].state == FaceState::Live && merge_adjacent(f, MergeTest::Either))
                if (finished) return;
        }
    }

    // Of two faces about to merge, the one whose plane a coplanar merge keeps and the other is
    // judged against: the larger, and g on equal areas.
    bool first_is_larger(int f, int g) const { return mesh.faces[f].area > mesh.faces[g].area; }

    // The least and greatest distance of face f's corners from a plane.
    std::pair<double, double> corner_range(int f, const Plane& plane) const {
        double lo = INFINITY, hi = -INFINITY;
        int e0 = mesh.faces[f].edge, e = e0;
        do {
            const double d = plane.distance(pts[mesh.edges[e].vert]);
            lo = std::min(lo, d), hi = std::max(hi, d);
            e = mesh.edges[e].next;
        } while (e != e0);
        return {lo, hi};
    }

    // Looks for one neighbour of f to merge with; merges it and returns true, or returns false.
    bool merge_adjacent(int f, MergeTest test) {
        int e0 = mesh.faces[f].edge, e = e0;
        do {
            int g = mesh.twin_face(e);
            const Face& a = mesh.faces[f];
            const Face& b = mesh.faces[g];
            double g_above_f = a.plane.distance(b.centroid);
            double f_above_g = b.plane.distance(a.centroid);
            const bool f_larger = first_is_larger(f, g);
            bool do_merge = false;
            double measured = 0;
            if (test == MergeTest::Either) {
                measured = std::max(g_above_f, f_above_g);
                do_merge = measured > -eps;
            } else {
                // Judge the smaller face against the larger face's plane, which is more
                // reliable; a doubt the other way only flags f for the second pass.
                measured = f_larger ? g_above_f : f_above_g;
                double other = f_larger ? f_above_g : g_above_f;
                if (measured > -eps) do_merge = true;
                else if (other > -eps) mesh.faces[f].flagged = true;
            }
            if (do_merge && measured <= eps) {
                // Coplanar by the centroids. A coplanar merge keeps the larger face's plane, so
                // the smaller face's corners must lie within the tolerance of it, not only its
                // centroid (a triangle's apex is three times as far off). A corner of either
                // face above the other's plane makes the pair concave (merged and refitted);
                // the smaller's corner below the larger plane leaves a convex edge. (The larger
                // face's corners matter when the smaller is a sliver: its plane, fixed by a
                // short height, can pass well below the larger face's far corners.)
                const int lesser = f_larger ? g : f, greater = f_larger ? f : g;
                auto [lo, hi] = corner_range(lesser, mesh.faces[greater].plane);
                hi = std::max(hi, corner_range(greater, mesh.faces[lesser].plane).second);
                if (hi > eps) measured = hi;
                else if (lo <= -eps) do_merge = false;
            }
            if (do_merge) {
                MergeReason reason = measured > eps ? MergeReason::Concave : MergeReason::Coplanar;
                if (merge(f, e, reason, measured)) return true;
                if (finished) return false;
            }
            e = mesh.edges[e].next;
        } while (e != e0);
        return false;
    }

    // f absorbs the face across its edge e. Returns false (and changes nothing) when the two
    // faces touch along more than one chain of edges, which no convex pair does.
    bool merge(int f, int e, MergeReason reason, double measured) {
        const int g = mesh.twin_face(e);
        auto& E = mesh.edges;
        // The maximal chain of f's edges bordering g, first..last in f's order.
        int first = e, last = e;
        int guard = 0;
        while (mesh.twin_face(E[first].prev) == g && E[first].prev != e) {
            first = E[first].prev;
            if (++guard > 1 << 20) break;
        }
        while (mesh.twin_face(E[last].next) == g && E[last].next != first) last = E[last].next;
        if (E[last].next == first) {
            fail("faces " + std::to_string(id_of(f)) + " and " + std::to_string(id_of(g)) +
                 " share every edge");
            return false;
        }
        for (int x = E[last].next; x != first; x = E[x].next)
            if (mesh.twin_face(x) == g) return false;

        if (area_rounded_off.size() < mesh.faces.size()) area_rounded_off.resize(mesh.faces.size());
        area_rounded_off[f] = rounded_off_of(f);  // before the loops are joined
        const Vec3 g_rounded_off = rounded_off_of(g);
        ev_removed.clear();
        ev_also.clear();
        // Vertices strictly inside the chain belong only to f and g: they leave the hull.
        for (int x = first; x != last; x = E[x].next) ev_removed.push_back(mesh.head(x));

        const int f_before = E[first].prev, f_after = E[last].next;
        const int g_first = E[last].twin, g_last = E[first].twin;  // g's chain, in g's order
        const int g_after = E[g_last].next, g_before = E[g_first].prev;
        for (int x = g_after; x != g_first; x = E[x].next) E[x].face = f;
        E[f_before].next = g_after;
        E[g_after].prev = f_before;
        E[g_before].next = f_after;
        E[f_after].prev = g_before;
        for (int x = first;;) {  // free both sides of the chain
            int next = E[x].next;
            mesh.free_edge(E[x].twin);
            mesh.free_edge(x);
            if (x == last) break;
            x = next;
        }
        Face& gf = mesh.faces[g];
        const int g_id = gf.id;
        // A coplanar merge keeps the larger face's plane, the one the smaller was judged
        // against: refitting to the union let each merge of a chain tilt the plane by up to a
        // tolerance, and on thin slabs and near-duplicate clusters points ended tens of
        // tolerances outside (README, Known limits; tests/data/fuzz). Concave and inverted
        // merges refit, since neither plane describes the union there.
        const Plane kept_plane = first_is_larger(f, g) ? mesh.faces[f].plane : gf.plane;
        add_area(f, gf.area_vector, g_rounded_off);
        gf.state = FaceState::Merged;
        gf.edge = kNone;
        absorb_lists(f, gf);
        mesh.free_faces.push_back(g);
        mesh.faces[f].edge = f_after;
        ++merges;

        if (!remove_redundant_vertices(f)) return true;  // failed; finished is set
        compute_plane(f);
        if (reason == MergeReason::Coplanar) mesh.faces[f].plane = kept_plane;
        if (listener) {
            ev_polygon.clear();
            int x0 = mesh.faces[f].edge, x = x0;
            do { ev_polygon.push_back(E[x].vert); x = E[x].next; } while (x != x0);
            MergeEvent ev;
            ev.iteration = iteration;
            ev.face = mesh.faces[f].id;
            ev.absorbed = g_id;
            ev.reason = reason;
            ev.distance = measured;
            ev.tolerance = eps;
            ev.also_absorbed = ev_also;
            ev.polygon = ev_polygon;
            ev.removed_vertices = ev_removed;
            listener->on_event(ev);
        }
        // A vertex merged away lies within about a tolerance of the merged planes, but as
        // merges follow one another the planes drift, so it is sorted again with the orphans
        // (as Qhull re-tests the vertices of merged facets). At most kRequeues times a point,
        // so that it cannot cycle between vertex and orphan for ever.
        for (int v : ev_removed) {
            if (requeued.empty()) requeued.assign(pts.size(), 0);
            if (requeued[v] >= kRequeues) continue;
            ++requeued[v];
            orphans.push_back(v);
        }
        return true;
    }

    // After a merge, a vertex of f whose two edges border the same face h has degree two.
    // It is removed from h, or, if h is a triangle (which would collapse), h is absorbed.
    bool remove_redundant_vertices(int f) {
        auto& E = mesh.edges;
        for (bool changed = true; changed;) {
            changed = false;
            int e0 = mesh.faces[f].edge, a = e0;
            do {
                int b = E[a].next;
                int h = mesh.twin_face(a);
                if (h == mesh.twin_face(b)) {
                    fix_degree_two(f, a, b, h);
                    changed = true;
                    break;
                }
                a = b;
            } while (a != e0);
            if (finished) return false;
            if (mesh.vertex_count(f) < 3) {
                fail("face " + std::to_string(id_of(f)) + " collapsed to fewer than three vertices");
                return false;
            }
        }
        return true;
    }

    void fix_degree_two(int f, int a, int b, int h) {
        auto& E = mesh.edges;
        const int ta = E[a].twin, tb = E[b].twin;
        if (E[tb].next != ta) {
            fail("faces " + std::to_string(id_of(f)) + " and " + std::to_string(id_of(h)) +
                 " meet at a vertex in an inconsistent order");
            return;
        }
        ev_removed.push_back(E[b].vert);
        Face& hf = mesh.faces[h];
        if (mesh.vertex_count(h) == 3) {
            // h = (tb, ta, c); c runs from tail(a) to head(b), exactly what f needs.
            int c = E[ta].next;
            if (mesh.twin_face(c) == f) {
                fail("face " + std::to_string(id_of(h)) + " is enclosed by face " + std::to_string(id_of(f)));
                return;
            }
            int before = E[a].prev, after = E[b].next;
            E[c].face = f;
            E[before].next = c; E[c].prev = before;
            E[c].next = after; E[after].prev = c;
            mesh.faces[f].edge = c;
            for (int x : {a, b, ta, tb}) mesh.free_edge(x);
            add_area(f, hf.area_vector, {});  // h is a triangle
            hf.state = FaceState::Merged;
            hf.edge = kNone;
            absorb_lists(f, hf);
            ev_also.push_back(hf.id);
            mesh.free_faces.push_back(h);
            return;
        }
        // Drop the vertex: b starts where a did, tb skips ta. The triangle (u, v, w) cut off
        // at the vertex moves from f's area to h's (it bulged into f; now h covers it).
        {
            const Vec3 cut = triangle_area_vector(pts[E[a].vert], pts[E[b].vert], pts[mesh.head(b)]);
            add_area(f, cut * -1.0, {});
            add_area(h, cut, {});
        }
        int before = E[a].prev;
        E[b].vert = E[a].vert;
        E[before].next = b; E[b].prev = before;
        if (mesh.faces[f].edge == a) mesh.faces[f].edge = b;
        int after = E[ta].next;
        E[tb].next = after; E[after].prev = tb;
        if (hf.edge == ta) hf.edge = tb;
        mesh.free_edge(a);
        mesh.free_edge(ta);
        compute_plane(h);
        refit_lists(h);
    }

    // Appends p, d above hf, to hf's conflict list (which has room for it), keeping track of
    // the farthest point and recording the move.
    void push_outside(Face& hf, int p, double d) {
        PointList& list = lists[hf.conflict];
        if (hf.farthest == kNone || d > hf.farthest_distance) {
            hf.farthest = static_cast<int>(list.size());
            hf.farthest_distance = d;
        }
        list.push_back(p);
        if (listener) moves.assigned.push_back(p), moves.assigned_to.push_back(hf.id);
    }

    // h's plane moved (it lost a vertex): its outside and coplanar points are sorted again
    // against the new plane. Points now below it by more than the tolerance become orphans.
    void refit_lists(int h) {
        Face& hf = mesh.faces[h];
        refit_scratch.clear();
        for (int* l : {&hf.conflict, &hf.coplanar}) {
            if (*l == kNone) continue;
            refit_scratch.insert(refit_scratch.end(), lists[*l].begin(), lists[*l].end());
            release_list(*l);
            *l = kNone;
        }
        hf.farthest = kNone;
        hf.farthest_distance = 0;
        std::size_t outside = 0, coplanar = 0;
        for (int p : refit_scratch) {
            double d = hf.plane.distance(pts[p]);
            if (d > eps) ++outside;
            else if (d > -eps) ++coplanar;
        }
        if (outside > 0) {
            hf.conflict = acquire_list();
            lists[hf.conflict].start_fill(outside);
        }
        if (coplanar > 0) {
            hf.coplanar = acquire_list();
            lists[hf.coplanar].start_fill(coplanar);
        }
        for (int p : refit_scratch) {
            double d = hf.plane.distance(pts[p]);
            if (d > eps) {
                push_outside(hf, p, d);
            } else if (d > -eps) {
                lists[hf.coplanar].push_back(p);
                if (listener) { moves.coplanar.push_back(p); moves.coplanar_to.push_back(hf.id); }
            } else {
                orphans.push_back(p);
            }
        }
        if (outside > 0) queue_face(h, outside);
        emit_assignment();  // now, so the replay sees the moves in the order they happened
    }

    // Orphans go to the new face they are farthest above, or are inside the hull.
    void reassign_orphans() {
        std::size_t live = 0;
        for (int f : new_faces)
            if (mesh.faces[f].state == FaceState::Live) new_faces[live++] = f;
        new_faces.resize(live);
        std::size_t total = orphans.size();
        for (int l : orphan_lists) total += lists[l].size();
        distribute([&](auto&& fn, auto&& ahead) HULLSCOPE_INLINE {
            // The points are gathered from the input by index. In the first pass a second cursor
            // runs kAhead points ahead over the same lists and asks for their coordinates, so
            // that the cache misses overlap; it crosses from list to list, as most lists hold
            // only a few dozen points.
            constexpr bool kPrefetch = !std::is_null_pointer_v<std::remove_reference_t<decltype(ahead)>>;
            constexpr std::size_t kAhead = 32;
            const std::size_t lists_count = orphan_lists.size();
            std::size_t lead = 0, lead_at = 0;
            auto step_lead = [&]() HULLSCOPE_INLINE {
                if constexpr (kPrefetch) {
                    while (lead < lists_count && lead_at == lists[orphan_lists[lead]].size()) ++lead, lead_at = 0;
                    if (lead < lists_count) ahead(lists[orphan_lists[lead]][lead_at++]);
                }
            };
            for (std::size_t i = 0; i < kAhead; ++i) step_lead();
            for (int l : orphan_lists)
                for (int p : lists[l]) {
                    step_lead();
                    fn(p);
                }
            for (int p : orphans) fn(p);
        }, total, new_faces);
        for (int l : orphan_lists) release_list(l);
        orphan_lists.clear();
        orphans.clear();
    }

    // A point within the tolerance of its face's plane may lie well beside the face: where two
    // planes meet at a small sine (nearly one plane, or a knife edge such as a slab's rim, where
    // top and bottom meet at about 1e-13 radians), the tolerance reaches tolerance / sine past
    // their edge, and a new face across that edge can pass several tolerances below such a
    // point. So once the cone is merged and the orphans sorted, the coplanar points of the faces
    // it touches (and its own, some inherited in merges) are tried against the new faces beside
    // them; a point more than the tolerance above one becomes that face's outside point. Only
    // small sines can put a point that far beside a face, between the face and the new one or
    // the deleted one across the horizon, so pairs are tried when the face and the new face meet
    // at a small sine, or any horizon edge joined two such faces. Trying every pair scanned the
    // long coplanar lists on the flat sides of a box at every step: 10^5 points on a cube's
    // faces took four times as long.
    static constexpr double kShallowCos = 1 - 1e-9;  // sines under about 4.5e-5
    bool shallow_horizon = false;                    // set by find_horizon
    bool shallow(int f, int g) const {  // planes meeting at a small sine
        return std::fabs(dot(mesh.faces[f].plane.normal, mesh.faces[g].plane.normal)) > kShallowCos;
    }
    void recheck_coplanar_beside_cone() {
        ++visit_stamp;
        beside.clear();
        auto add = [&](int f) {  // the faces with coplanar points, once each
            if (mesh.faces[f].coplanar == kNone || mesh.faces[f].visit == visit_stamp) return;
            mesh.faces[f].visit = visit_stamp;
            beside.push_back(f);
        };
        for (int f : new_faces) {
            if (mesh.faces[f].state != FaceState::Live) continue;
            add(f);
            int e0 = mesh.faces[f].edge, e = e0;
            do { add(mesh.twin_face(e)); e = mesh.edges[e].next; } while (e != e0);
        }
        lifted.clear();
        for (int g : beside) {
            Face& gf = mesh.faces[g];
            beside_new.clear();
            int e0 = gf.edge, e = e0;
            do {
                const int h = mesh.twin_face(e);
                if (mesh.faces[h].created == iteration &&
                    (shallow_horizon || shallow(g, h)) &&
                    std::find(beside_new.begin(), beside_new.end(), h) == beside_new.end())
                    beside_new.push_back(h);
                e = mesh.edges[e].next;
            } while (e != e0);
            if (beside_new.empty()) continue;
            PointList& list = lists[gf.coplanar];
            std::size_t kept = 0;
            for (std::size_t i = 0; i < list.size(); ++i) {
                const int p = list[i];
                double best = eps;
                int to = kNone;
                for (int h : beside_new) {
                    const double d = mesh.faces[h].plane.distance(pts[p]);
                    if (d > best) best = d, to = h;
                }
                if (to == kNone) list[kept++] = p;
                else lifted.push_back({to, best, p});
            }
            list.truncate(kept);
            if (kept == 0) {
                release_list(gf.coplanar);
                gf.coplanar = kNone;
            }
        }
        if (lifted.empty()) return;
        std::stable_sort(lifted.begin(), lifted.end(), [](const Lifted& a, const Lifted& b) { return a.face < b.face; });
        for (std::size_t i = 0; i < lifted.size();) {
            const int h = lifted[i].face;
            std::size_t j = i;
            while (j < lifted.size() && lifted[j].face == h) ++j;
            Face& hf = mesh.faces[h];
            if (hf.conflict == kNone) hf.conflict = acquire_list(), hf.farthest = kNone;  // pooled lists come back empty
            lists[hf.conflict].grow(j - i);
            for (std::size_t x = i; x < j; ++x) push_outside(hf, lifted[x].point, lifted[x].distance);
            queue_face(h, lists[hf.conflict].size());
            i = j;
        }
        emit_assignment();
    }

    void finish() {
        finished = true;
        if (listener) {
            int faces = 0, half_edges = 0, vertices = 0;
            std::vector<char> seen(pts.size(), 0);
            for (const HalfEdge& e : mesh.edges) {
                if (e.face == kNone) continue;
                ++half_edges;
                if (!seen[e.vert]) { seen[e.vert] = 1; ++vertices; }
            }
            for (const Face& f : mesh.faces) faces += f.state == FaceState::Live;
            DoneEvent ev;
            ev.iterations = iteration;
            ev.vertices = vertices;
            ev.faces = faces;
            ev.edges = half_edges / 2;
            ev.merges = merges;
            ev.inverted_repairs = repairs;
            ev.tolerance = eps;
            listener->on_event(ev);
        }
    }

    void flat_hull(Hull& h) const;
    // The hull as it stands. `consume` (build()): the working memory is freed first and the
    // mesh handed back as the hull is written (see mesh_to_hull), which ends the run.
    Hull make_hull(bool consume) {
        Hull h;
        h.status = status;
        h.message = message;
        h.dimension = dimension;
        h.tolerance = eps;
        h.tolerance_raised_from = thin_slab_tolerance;
        h.iterations = iteration;
        h.merges = merges;
        h.inverted_repairs = repairs;
        h.fallback = fallback;
        std::copy(std::begin(extents), std::end(extents), h.extents);
        h.dropped_axis = dropped_axis;
        if (consume) release_working_memory();
        if (status != HullStatus::Ok) return h;
        if (dimension < 3) {
            flat_hull(h);
            return h;
        }
        detail::mesh_to_hull(mesh, pts, consume, h);
        return h;
    }

    // Everything but the mesh and the run's results: conflict lists, queues, scratch. The
    // recorded moves keep their capacity for the next run: they exist only with a listener,
    // which keeps more than they do, and regrowing them made a logged build a fifth slower.
    void release_working_memory() {
        auto free = [](auto&... held) { ((held = std::remove_reference_t<decltype(held)>()), ...); };
        free(lists, free_lists, target, big, small, orphans, orphan_lists, refit_scratch, requeued,
             vertex_stamp, mesh.free_edges, mesh.free_faces);
    }
};

// A lower-dimensional hull: its vertices, and a polygon as two faces back to back.
void QuickHull3D::Impl::flat_hull(Hull& h) const {
    std::vector<int> sorted = flat;
    std::sort(sorted.begin(), sorted.end());
    for (int p : sorted) {
        h.vertices.push_back(p);
        h.positions.push_back(pts[p]);
    }
    if (dimension != 2) return;
    const int n = static_cast<int>(flat.size());
    std::vector<int> front(n);
    for (int i = 0; i < n; ++i)
        front[i] = static_cast<int>(std::lower_bound(sorted.begin(), sorted.end(), flat[i]) - sorted.begin());
    // The polygon's area vector, summed over a fan of triangles from the first vertex, each
    // normal computed without cancellation: a needle-shaped polygon, or one far from the origin,
    // would otherwise get a plane its own vertices are far from. Both sums are compensated, as
    // for a merged face.
    AccurateSum area_sum, vertex_sum;
    for (int i = 0; i < n; ++i) vertex_sum.add(pts[flat[i]]);
    const Vec3 centroid = vertex_sum.value() * (1.0 / n);
    for (int i = 1; i + 1 < n; ++i)
        area_sum.add(accurate_cross(pts[flat[i]] - pts[flat[0]], pts[flat[i + 1]] - pts[flat[0]]));
    const Vec3 area = area_sum.value();
    const double len = length(area);
    const Vec3 normal = len > 0 ? area * (1.0 / len) : flat_normal;
    HullFace f0, f1;
    f0.vertices = front;
    f0.plane = {normal, dot(normal, centroid)};
    f1.vertices.assign(front.rbegin(), front.rend());
    f1.plane = {normal * -1.0, -dot(normal, centroid)};
    h.faces = {std::move(f0), std::move(f1)};
    // Half-edge i of the front runs front[i] -> front[i+1]; half-edge n + j of the back runs
    // back[j] -> back[j+1] with back[j] = front[n-1-j], so its twin is front edge n-2-j.
    h.edges.resize(2 * n);
    for (int i = 0; i < n; ++i) {
        h.edges[i] = {front[i], (i + 1) % n, n + ((2 * n - 2 - i) % n), 0};
        const int j = i;
        h.edges[n + j] = {front[n - 1 - j], n + (j + 1) % n, (2 * n - 2 - j) % n, 1};
    }
}

QuickHull3D::QuickHull3D() : impl_(std::make_unique<Impl>()) {}
QuickHull3D::~QuickHull3D() = default;

Hull QuickHull3D::build(std::span<const Vec3> points, const HullOptions& options,
                        HullListener* listener) {
    if (start(points, options, listener) == HullStatus::Ok)
        while (step()) {}
    return impl_->make_hull(true);
}

HullStatus QuickHull3D::start(std::span<const Vec3> points, const HullOptions& options,
                              HullListener* listener) {
    return impl_->start(points, options, listener);
}
bool QuickHull3D::step() { return impl_->step(); }
Hull QuickHull3D::hull() const { return impl_->make_hull(false); }
const HalfEdgeMesh& QuickHull3D::mesh() const { return impl_->mesh; }
std::span<const Vec3> QuickHull3D::points() const { return impl_->pts; }
double QuickHull3D::tolerance() const { return impl_->eps; }
int QuickHull3D::iteration() const { return impl_->iteration; }
HullStatus QuickHull3D::status() const { return impl_->status; }
Vec3 QuickHull3D::reference_point() const { return impl_->reference; }

std::vector<int> QuickHull3D::conflict_points(int face) const {
    std::vector<int> out;
    const auto& faces = impl_->mesh.faces;
    if (face < 0 || face >= static_cast<int>(faces.size())) return out;
    int l = faces[face].conflict;
    if (faces[face].state != FaceState::Live || l == kNone) return out;
    out.assign(impl_->lists[l].begin(), impl_->lists[l].end());
    return out;
}

}  // namespace hullscope
