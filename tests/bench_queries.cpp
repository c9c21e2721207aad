// Point and ray queries a second on greedy hulls of 64 and 256 vertices, over the compact
// hull's contiguous planes against the same planes read from a Hull's faces (each plane inside
// its HullFace, beside the face's vertex list): what the compact layout gains.
//
//   bench_queries             10^6 queries of each kind, median of 5 rounds
//   bench_queries --quick     10^4 queries, one round (ctest's bench_queries_smoke)
//
// The points are uniform in [-1.2, 1.2]^3 around a hull of a unit ball; the rays start on a
// sphere of radius 3 and aim at a point of the ball of radius 0.5, so most of them hit.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <vector>

#include "hullscope/compact_hull.hpp"
#include "hullscope/generators.hpp"
#include "hullscope/hull_queries.hpp"
#include "hullscope/quickhull.hpp"

#include "bench_timing.hpp"

using namespace hullscope;

namespace {

using test::median;

template <class F> double seconds(F&& f) { return test::time_ms(f) / 1000; }

}  // namespace

int main(int argc, char** argv) {
    const bool quick = argc > 1 && std::strcmp(argv[1], "--quick") == 0;
    const std::size_t n = quick ? 10'000 : 1'000'000;
    const int rounds = quick ? 1 : 5;
    std::vector<Vec3> points = gen::uniform_cube(n, 3);
    for (Vec3& p : points) p = p * 1.2;
    const std::vector<Vec3> starts = gen::on_sphere(n, 4), aims = gen::uniform_ball(n, 5);
    std::printf("queries a second, %zu points and %zu rays, median of %d rounds\n\n", n, n, rounds);
    std::printf("%8s %6s %8s %8s | %12s %12s %6s | %12s %12s %6s\n", "vertices", "faces", "compact", "32-bit",
                "points/s hull", "compact", "gain", "rays/s hull", "compact", "gain");
    for (int k : {64, 256}) {
        HullOptions o;
        o.max_vertices = k;
        const Hull hull = QuickHull3D().build(gen::uniform_ball(100'000, 1), o);
        const CompactHull compact = make_compact_hull(hull);
        std::vector<double> ph, pc, rh, rc;
        for (int r = 0; r < rounds; ++r) {
            long long a = 0, b = 0;
            ph.push_back(n / seconds([&] { for (const Vec3& p : points) a += query_point(hull, p, hull.tolerance).face; }));
            pc.push_back(n / seconds([&] {
                for (const Vec3& p : points) b += query_point(compact.planes(), p, compact.tolerance()).face;
            }));
            rh.push_back(n / seconds([&] {
                for (std::size_t i = 0; i < n; ++i) a += query_ray(hull, starts[i] * 3.0, aims[i] * 0.5 - starts[i] * 3.0).exit_face;
            }));
            rc.push_back(n / seconds([&] {
                for (std::size_t i = 0; i < n; ++i)
                    b += query_ray(compact.planes(), starts[i] * 3.0, aims[i] * 0.5 - starts[i] * 3.0).exit_face;
            }));
            // The answers' sum: used, so that nothing is optimised away, and the same on both.
            if (a != b) {
                std::printf("the compact hull answered differently\n");
                return 1;
            }
        }
        std::printf("%8zu %6zu %8zu %8zu | %12.3g %12.3g %6.2f | %12.3g %12.3g %6.2f\n", hull.vertices.size(),
                    hull.faces.size(), compact.bytes(), compact.bytes_with_32_bit_indices(), median(ph), median(pc),
                    median(pc) / median(ph), median(rh), median(rc), median(rc) / median(rh));
    }
    return 0;
}
