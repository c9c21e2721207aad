#include "hullscope/qhull_reference.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <memory>

#include <libqhull_r/qhull_ra.h>  // declares its functions extern "C" itself

namespace hullscope {

namespace {

// Qhull's error stream, captured in memory so that failures are reported, not printed.
class ErrorStream {
public:
    ErrorStream() : file_(open_memstream(&buf_, &len_)) {}
    ~ErrorStream() {
        close();
        std::free(buf_);
    }
    ErrorStream(const ErrorStream&) = delete;
    ErrorStream& operator=(const ErrorStream&) = delete;
    FILE* file() const { return file_; }
    std::string text() {
        close();
        return buf_ ? std::string(buf_, len_) : std::string();
    }

private:
    void close() {
        if (file_) std::fclose(file_);
        file_ = nullptr;
    }
    char* buf_ = nullptr;
    std::size_t len_ = 0;
    FILE* file_;
};

std::vector<coordT> to_coords(std::span<const Vec3> points) {
    std::vector<coordT> coords;
    coords.reserve(points.size() * 3);
    for (const Vec3& p : points) {
        coords.push_back(p.x);
        coords.push_back(p.y);
        coords.push_back(p.z);
    }
    return coords;
}

// One Qhull run on prepared coordinates; qhT is allocated and freed here, so calls are
// independent (and could run on several threads).
QhullResult run(coordT* coords, int n, const char* options, bool with_facets, int dim = 3) {
    QhullResult result;
    ErrorStream err;
    FILE* errfile = err.file() ? err.file() : stderr;
    auto qh_storage = std::make_unique<qhT>();
    qhT* qh = qh_storage.get();
    qh_zero(qh, errfile);
    std::string command = options;  // qh_new_qhull wants a mutable string
    // outfile = nullptr: Qhull prepares its output but prints nothing.
    result.exit_code = qh_new_qhull(qh, dim, n, coords, False, command.data(), nullptr, errfile);
    result.ok = result.exit_code == 0;
    if (result.ok) {
        // The vertices of the facets (not qh->vertex_list, which may hold vertices that
        // merging left without a facet).
        std::vector<char> on_hull(static_cast<std::size_t>(n), 0);
        facetT* facet;
        vertexT *vertex, **vertexp;
        FORALLfacets {
            ++result.facet_count;
            std::vector<int> ids;
            FOREACHvertex_(facet->vertices) {
                const int id = qh_pointid(qh, vertex->point);
                if (id >= 0 && id < n) on_hull[static_cast<std::size_t>(id)] = 1;
                if (with_facets) ids.push_back(id);
            }
            if (with_facets) {
                std::sort(ids.begin(), ids.end());
                result.facets.push_back(std::move(ids));
                result.planes.push_back(Plane{{facet->normal[0], facet->normal[1],
                                               dim == 3 ? facet->normal[2] : 0.0},
                                              -facet->offset});
            }
        }
        for (int i = 0; i < n; ++i)
            if (on_hull[static_cast<std::size_t>(i)]) result.vertices.push_back(i);
    }
    qh_freeqhull(qh, !qh_ALL);
    int curlong = 0, totlong = 0;
    qh_memfreeshort(qh, &curlong, &totlong);
    if (!result.ok) {
        result.message = err.text();
        if (result.message.empty()) result.message = "qhull failed without a message";
    }
    return result;
}

}  // namespace

QhullResult qhull_hull(std::span<const Vec3> points, const char* options, bool with_facets) {
    std::vector<coordT> coords = to_coords(points);
    return run(coords.data(), static_cast<int>(points.size()), options, with_facets);
}

QhullResult qhull_hull_in_place(std::span<const Vec3> points, const char* options) {
    static_assert(sizeof(Vec3) == 3 * sizeof(coordT));
    // Qhull reads the points and leaves them as they are with these options (ismalloc False).
    auto* coords = const_cast<coordT*>(&points.data()->x);
    return run(coords, static_cast<int>(points.size()), options, false);
}

QhullResult qhull_hull_2d(std::span<const Vec3> points, const char* options) {
    std::vector<coordT> coords;
    coords.reserve(points.size() * 2);
    for (const Vec3& p : points) {
        coords.push_back(p.x);
        coords.push_back(p.y);
    }
    return run(coords.data(), static_cast<int>(points.size()), options, true, 2);
}

QhullTiming time_qhull(std::span<const Vec3> points, int repeats, const char* options) {
    QhullTiming timing;
    std::vector<coordT> coords = to_coords(points);
    for (int r = 0; r < std::max(repeats, 1); ++r) {
        const auto t0 = std::chrono::steady_clock::now();
        timing.result = run(coords.data(), static_cast<int>(points.size()), options, false);
        const auto t1 = std::chrono::steady_clock::now();
        timing.runs_ms.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
    }
    std::vector<double> sorted = timing.runs_ms;
    std::sort(sorted.begin(), sorted.end());
    const std::size_t m = sorted.size();
    timing.median_ms = m % 2 ? sorted[m / 2] : 0.5 * (sorted[m / 2 - 1] + sorted[m / 2]);
    return timing;
}

double max_plane_distance(std::span<const Plane> planes, Vec3 p) {
    double best = -std::numeric_limits<double>::infinity();
    for (const Plane& plane : planes) best = std::max(best, plane.distance(p));
    return best;
}

}  // namespace hullscope
