// Which face's list each point goes to: the counting sort that hands points to the candidate
// faces' conflict and coplanar lists (the hottest loop of a build), the orphans of deleted and
// refitted faces sorted again, and the coplanar points tried against the new faces beside them.

#include <algorithm>
#include <cmath>
#include <type_traits>

#include "quickhull_impl.hpp"

// The per-point lambdas of distribute() must be inlined into its loops; GCC otherwise calls
// them once a point through a closure, which halves the speed of the hottest loop.
#if defined(__GNUC__)
#define HULLSCOPE_INLINE __attribute__((always_inline))
#else
#define HULLSCOPE_INLINE
#endif

namespace hullscope {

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
void QuickHull3D::Impl::distribute(Visit&& visit, std::size_t expected, std::span<const int> candidates) {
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
                f.conflict = lists.acquire();
                f.farthest = kNone;
            }
            const int base = static_cast<int>(lists[f.conflict].size());
            if (f.farthest == kNone || cand_best[j] > f.farthest_distance) {
                f.farthest = base + cand_best_at[j];
                f.farthest_distance = cand_best[j];
            }
            queue_face(candidates[j], cand_count[j]);
        }
        if (cand_count[k + j] > 0 && f.coplanar == kNone) f.coplanar = lists.acquire();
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
    detail::MoveCursors moves;
    if (narrate.listening()) moves = narrate.reserve_moves(mesh, candidates, cand_count);
    const int* t = target.data();
    int** out = cand_out.data();
    auto second_pass = [&]<bool kRecording>() {
        visit([&](int p) HULLSCOPE_INLINE {
            const int slot = *t++;
            *out[slot] = p;
            out[slot] += slot < 2 * k;  // interior points stay on the sink
            if constexpr (kRecording) {
                const int cls = static_cast<int>(slot >= k) + static_cast<int>(slot >= 2 * k);
                *moves.points[cls]++ = p;
                *moves.faces[cls] = moves.face_ids[slot - cls * k];
                moves.faces[cls] += cls < 2;
            }
        }, nullptr);
    };
    if (narrate.listening()) second_pass.template operator()<true>();
    else second_pass.template operator()<false>();
    for (int slot = 0; slot < 2 * k; ++slot)
        if (cand_list[slot]) cand_list[slot]->commit(cand_count[slot]);
    narrate.points_sorted();
}

// Every point but the simplex's own goes to the face it is farthest above, or is inside.
void QuickHull3D::Impl::distribute_remaining(const int (&simplex)[4], std::span<const int> faces) {
    const auto [a, b, c, d] = simplex;
    const int n = static_cast<int>(pts.size());
    distribute([&](auto&& fn, auto&&) HULLSCOPE_INLINE {  // in order: nothing to prefetch
        for (int i = 0; i < n; ++i)
            if (i != a && i != b && i != c && i != d) fn(i);
    }, n - 4, faces);
}

// Orphans go to the new face they are farthest above, or are inside the hull.
void QuickHull3D::Impl::reassign_orphans() {
    std::size_t live = 0;
    for (int f : new_faces)
        if (mesh.faces[f].state == FaceState::Live) new_faces[live++] = f;
    new_faces.resize(live);
    const std::size_t total = orphans.size() + lists.orphaned_points();
    const std::vector<int>& orphan_lists = lists.orphaned();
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
    lists.release_orphaned();
    orphans.clear();
}

// A vertex merged away lies within about a tolerance of the merged planes, but as merges
// follow one another the planes drift, so it is sorted again with the orphans (as Qhull
// re-tests the vertices of merged facets). At most kRequeues times a point, so that it cannot
// cycle between vertex and orphan for ever.
void QuickHull3D::Impl::requeue_merged_vertices() {
    for (int v : merge_removed) {
        if (requeued.empty()) requeued.assign(pts.size(), 0);
        if (requeued[v] >= kRequeues) continue;
        ++requeued[v];
        orphans.push_back(v);
    }
}

// Appends p, d above hf, to hf's conflict list (which has room for it), keeping track of
// the farthest point and recording the move.
void QuickHull3D::Impl::push_outside(Face& hf, int p, double d) {
    detail::PointList& list = lists[hf.conflict];
    if (hf.farthest == kNone || d > hf.farthest_distance) {
        hf.farthest = static_cast<int>(list.size());
        hf.farthest_distance = d;
    }
    list.push_back(p);
    narrate.point_outside(p, hf.id);
}

// h's plane moved (it lost a vertex): its outside and coplanar points are sorted again
// against the new plane. Points now below it by more than the tolerance become orphans.
void QuickHull3D::Impl::refit_lists(int h) {
    Face& hf = mesh.faces[h];
    refit_scratch.clear();
    for (int* l : {&hf.conflict, &hf.coplanar}) {
        if (*l == kNone) continue;
        refit_scratch.insert(refit_scratch.end(), lists[*l].begin(), lists[*l].end());
        lists.release(*l);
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
        hf.conflict = lists.acquire();
        lists[hf.conflict].start_fill(outside);
    }
    if (coplanar > 0) {
        hf.coplanar = lists.acquire();
        lists[hf.coplanar].start_fill(coplanar);
    }
    for (int p : refit_scratch) {
        double d = hf.plane.distance(pts[p]);
        if (d > eps) {
            push_outside(hf, p, d);
        } else if (d > -eps) {
            lists[hf.coplanar].push_back(p);
            narrate.point_coplanar(p, hf.id);
        } else {
            orphans.push_back(p);
        }
    }
    if (outside > 0) queue_face(h, outside);
    // Its moves are told with the merge that refitted h, after h's new plane (Narrator::tell_merge).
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
void QuickHull3D::Impl::recheck_coplanar_beside_cone() {
    find_coplanar_beside_cone();
    lifted.clear();
    for (int g : beside) lift_coplanar_points(g);
    if (lifted.empty()) return;
    std::stable_sort(lifted.begin(), lifted.end(), [](const Lifted& a, const Lifted& b) { return a.face < b.face; });
    for (std::size_t i = 0; i < lifted.size();) {
        const int h = lifted[i].face;
        std::size_t j = i;
        while (j < lifted.size() && lifted[j].face == h) ++j;
        Face& hf = mesh.faces[h];
        if (hf.conflict == kNone) hf.conflict = lists.acquire(), hf.farthest = kNone;  // pooled lists come back empty
        lists[hf.conflict].grow(j - i);
        for (std::size_t x = i; x < j; ++x) push_outside(hf, lifted[x].point, lifted[x].distance);
        queue_face(h, lists[hf.conflict].size());
        i = j;
    }
    narrate.points_sorted();
}

// Into `beside`: the live new faces and their neighbours that have coplanar points, once each.
void QuickHull3D::Impl::find_coplanar_beside_cone() {
    ++visit_stamp;
    beside.clear();
    auto add = [&](int f) {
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
}

// Face g's coplanar points more than the tolerance above a new face beside it (at a small
// sine) leave its list for `lifted`, each with the new face it is farthest above. A new face's
// short list is tried against every new face beside it: it may hold points handed over by an
// old face it absorbed, never tried against the cone (on clusters a few tolerances wide one
// ended 4.6 tolerances above the new face beside). A long list is a large flat face's, handed
// on at every merge into it: trying it each time made a build on a cube's faces ten times slower.
void QuickHull3D::Impl::lift_coplanar_points(int g) {
    Face& gf = mesh.faces[g];
    constexpr std::size_t kShortList = 32;
    const bool g_is_new = gf.created == iteration && lists[gf.coplanar].size() <= kShortList;
    beside_new.clear();
    int e0 = gf.edge, e = e0;
    do {
        const int h = mesh.twin_face(e);
        if (mesh.faces[h].created == iteration &&
            (g_is_new || shallow_horizon || shallow(g, h)) &&
            std::find(beside_new.begin(), beside_new.end(), h) == beside_new.end())
            beside_new.push_back(h);
        e = mesh.edges[e].next;
    } while (e != e0);
    if (beside_new.empty()) return;
    detail::PointList& list = lists[gf.coplanar];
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
        lists.release(gf.coplanar);
        gf.coplanar = kNone;
    }
}

}  // namespace hullscope
