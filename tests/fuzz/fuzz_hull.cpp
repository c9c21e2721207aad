// libFuzzer target: QuickHull3D::build on arbitrary point sets (see hull_input.hpp for how bytes
// become points), then, when the status is Ok, validate(hull, points) on the finished hull.
//
// A finding is a crash or sanitizer report, a hang (-timeout), an exception, a hull with status
// Ok that the validator rejects, or one whose counts do not add up (a 3-D hull with fewer than 4
// vertices or faces). Statuses TooFewPoints and Invalid are expected answers. Failed
// (the builder gave up and said so) is not fatal by default; HULLSCOPE_FUZZ_ABORT_ON_FAILED=1
// makes it one.
//
// HULLSCOPE_FUZZ_PRINT=1: print each input's points in qhull format on standard output (run the
// binary on a crash file to get a reproducer for `hullscope hull`).
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <span>
#include <vector>

#include "hull_input.hpp"
#include "hullscope/quickhull.hpp"
#include "hullscope/validate.hpp"

namespace {

bool env_set(const char* name) {
    const char* v = std::getenv(name);
    return v && *v && *v != '0';
}

void print_points(const std::vector<hullscope::Vec3>& points) {
    std::printf("3 fuzz_hull input\n%zu\n", points.size());
    for (const hullscope::Vec3& p : points) std::printf("%.17g %.17g %.17g\n", p.x, p.y, p.z);
    std::fflush(stdout);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const bool print = env_set("HULLSCOPE_FUZZ_PRINT");
    static const bool abort_on_failed = env_set("HULLSCOPE_FUZZ_ABORT_ON_FAILED");
    std::vector<hullscope::Vec3> points = hullscope::fuzz::decode_points(data, size);
    if (print) print_points(points);

    hullscope::QuickHull3D qh;
    hullscope::Hull hull = qh.build(points);
    if (print)
        std::fprintf(stderr, "status %s: %s\n", hullscope::hull_status_name(hull.status), hull.message.c_str());
    if (hull.status == hullscope::HullStatus::Failed) {
        if (abort_on_failed) {
            std::fprintf(stderr, "fuzz_hull: status failed: %s\n", hull.message.c_str());
            std::abort();
        }
        return 0;
    }
    if (hull.status != hullscope::HullStatus::Ok) return 0;

    // A 3-D hull has at least a tetrahedron; lower dimensions (the fallbacks: a polygon, a
    // segment, a point) are judged by validate() alone.
    if (hull.positions.size() != hull.vertices.size() ||
        (hull.dimension == 3 && (hull.vertices.size() < 4 || hull.faces.size() < 4))) {
        std::fprintf(stderr, "fuzz_hull: status ok, dimension %d, but %zu vertices, %zu positions, %zu faces\n",
                     hull.dimension, hull.vertices.size(), hull.positions.size(), hull.faces.size());
        std::abort();
    }
    hullscope::ValidationReport report = hullscope::validate(hull, std::span<const hullscope::Vec3>(points));
    if (!report.ok()) {
        std::fprintf(stderr, "fuzz_hull: validate failed on %zu points (tolerance %.17g, %zu vertices, %zu faces; "
                             "max outside %.3g, concavity %.3g, unflatness %.3g):\n",
                     points.size(), hull.tolerance, hull.vertices.size(), hull.faces.size(), report.max_outside,
                     report.max_concavity, report.max_unflatness);
        for (const auto& issue : report.issues)
            std::fprintf(stderr, "  %s: %s\n", issue.invariant.c_str(), issue.detail.c_str());
        std::abort();
    }
    return 0;
}
