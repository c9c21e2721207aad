// Real inputs that broke other hull libraries (corpus/cases) and Jolt's 6,755 game clouds
// (corpus/jolt/convex_hulls.bin). Every hull must be valid and contain every point: 3-D hulls,
// and the flat polygons, segments and points of lower-dimensional inputs, which are counted.
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "hull_checks.hpp"
#include "hullscope/quickhull.hpp"
#include "hullscope/validate.hpp"
#include "hullscope/qhull_reference.hpp"

namespace fs = std::filesystem;

namespace hullscope {
namespace {

constexpr double kFactor = 4.0;  // as ValidationLimits' default
constexpr int kShownFailures = 20;

const fs::path kCorpus = HULLSCOPE_CORPUS_DIR;

// A small reader of its own, so these tests do not depend on src/io: one point a line, `dims`
// numbers separated by blanks or commas, '#' comment lines. Returns false with a message on a
// malformed line.
bool read_text_points(const fs::path& path, int dims, std::vector<Vec3>& out, std::string& error) {
    std::ifstream in(path);
    if (!in) {
        error = "cannot open " + path.string();
        return false;
    }
    std::string line;
    for (int lineno = 1; std::getline(in, line); ++lineno) {
        std::replace(line.begin(), line.end(), ',', ' ');
        const auto first = line.find_first_not_of(" \t\r");
        if (first == std::string::npos || line[first] == '#') continue;
        std::istringstream fields(line);
        double c[3] = {0, 0, 0};
        for (int i = 0; i < dims; ++i)
            if (!(fields >> c[i])) {
                error = path.filename().string() + ":" + std::to_string(lineno) + ": expected " +
                        std::to_string(dims) + " numbers";
                return false;
            }
        std::string rest;
        if (fields >> rest) {
            error = path.filename().string() + ":" + std::to_string(lineno) + ": extra field";
            return false;
        }
        out.push_back({c[0], c[1], c[2]});
    }
    return true;
}

std::uint32_t le32(const unsigned char* b) {
    return std::uint32_t(b[0]) | std::uint32_t(b[1]) << 8 | std::uint32_t(b[2]) << 16 |
           std::uint32_t(b[3]) << 24;
}

// convex_hulls.bin: repeated { uint32 LE n; n x 3 float32 LE }.
bool read_jolt(const fs::path& path, std::vector<std::vector<Vec3>>& clouds, std::string& error) {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        error = "cannot open " + path.string();
        return false;
    }
    const std::vector<unsigned char> data((std::istreambuf_iterator<char>(in)),
                                          std::istreambuf_iterator<char>());
    std::size_t pos = 0;
    while (pos < data.size()) {
        if (data.size() - pos < 4) {
            error = "truncated count at byte " + std::to_string(pos);
            return false;
        }
        const std::size_t n = le32(&data[pos]);
        pos += 4;
        if ((data.size() - pos) / 12 < n) {
            error = "cloud " + std::to_string(clouds.size()) + " truncated at byte " +
                    std::to_string(pos);
            return false;
        }
        std::vector<Vec3> cloud(n);
        for (Vec3& p : cloud) {
            float c[3];
            for (float& f : c) {
                f = std::bit_cast<float>(le32(&data[pos]));
                pos += 4;
            }
            p = {c[0], c[1], c[2]};
        }
        clouds.push_back(std::move(cloud));
    }
    return true;
}

double extent(std::span<const Vec3> pts) {  // the bounding box's diagonal
    if (pts.empty()) return 0;
    Vec3 lo = pts[0], hi = pts[0];
    for (const Vec3& p : pts) {
        lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
        hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
    }
    return length(hi - lo);
}

// The distinct positions of the given points, sorted.
std::vector<std::tuple<double, double, double>> positions(std::span<const Vec3> pts,
                                                          const std::vector<int>& ids) {
    std::vector<std::tuple<double, double, double>> out;
    for (int i : ids) {
        const Vec3 p = pts[static_cast<std::size_t>(i)];
        out.emplace_back(p.x, p.y, p.z);
    }
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
}

std::string issues_text(const ValidationReport& r) {
    std::string s;
    for (const auto& i : r.issues) s += "  " + i.invariant + ": " + i.detail + "\n";
    return s;
}

// What one corpus run found, printed at the end.
struct Tally {
    int inputs = 0, ok = 0, lower = 0, other = 0, qhull_differs = 0, qhull_failed = 0;
    int failed = 0;  // inputs with a failed check; the first kShownFailures are reported whole
    int lower_qhull_3d = 0;  // of lower dimension here, a 3-D hull for Qhull
    double worst_relative_outside = 0;  // max over inputs of (max outside distance) / extent
    std::string worst_name;
    std::vector<std::string> differ_names, lower_names;  // the first few, for the log

    static void note(std::vector<std::string>& names, const std::string& name) {
        if (names.size() < 12) names.push_back(name);
    }

    void print(const char* what) const {
        std::cout << "[ corpus ] " << what << ": " << inputs << " inputs, " << ok << " hulls, "
                  << "(" << lower << " of them flat, collinear or coincident), " << other
                  << " other status, " << failed
                  << " failing checks; vertex set differs "
                  << "from Qhull's in " << qhull_differs << " (Qhull failed on " << qhull_failed
                  << "); worst outside distance / extent " << worst_relative_outside
                  << (worst_name.empty() ? "" : " (" + worst_name + ")") << "\n";
        std::cout << "[ corpus ] " << what << ": of lower dimension here but a 3-D hull for "
                  << "Qhull: " << lower_qhull_3d << "\n";
        auto list = [](const char* title, const std::vector<std::string>& names) {
            if (names.empty()) return;
            std::cout << "[ corpus ]   " << title << ":";
            for (const auto& n : names) std::cout << " " << n << ";";
            std::cout << "\n";
        };
        list("vertex set differs from Qhull's", differ_names);
        list("of lower dimension", lower_names);
    }
};

// The points on the two axes a flat hull was computed on (x, y of the result), for Qhull in 2-D.
std::vector<Vec3> dropped(std::span<const Vec3> pts, int axis) {
    std::vector<Vec3> out;
    out.reserve(pts.size());
    for (const Vec3& p : pts) out.push_back({component(p, (axis + 1) % 3), component(p, (axis + 2) % 3), 0});
    return out;
}

// Builds, checks and tallies one input; returns the hull for further expectations.
Hull check_input(std::span<const Vec3> pts, const std::string& name, Tally& tally) {
    ++tally.inputs;
    QuickHull3D qh;
    Hull hull = qh.build(pts);
    if (hull.status == HullStatus::Ok && hull.dimension < 3) {
        ++tally.lower;
        const auto ref = qhull_hull(pts, kQhullOptions, false);
        if (ref.ok) ++tally.lower_qhull_3d;
        Tally::note(tally.lower_names,
                    name + " (" + std::string(enum_name(hull.fallback)) +
                        (ref.ok ? ", Qhull: " + std::to_string(ref.vertices.size()) + " vertices in 3-D)"
                                : ")"));
    }
    std::string failure;
    if (hull.status != HullStatus::Ok) {
        ++tally.other;
        failure = std::string(hull_status_name(hull.status)) + ": " + hull.message + "\n";
    } else {
        ++tally.ok;
        const ValidationReport report = validate(hull, pts, ValidationLimits{kFactor, 20});
        if (!report.ok()) failure += "validate():\n" + issues_text(report);
        const auto problems = test::check_hull(hull, pts, kFactor);
        if (!problems.empty()) failure += "independent checks:\n" + test::join_lines(problems);
    }
    if (!failure.empty()) {
        // A systematic bug would fail thousands of clouds: show the first few in full.
        if (++tally.failed <= kShownFailures) ADD_FAILURE() << name << ": " << failure;
        return hull;
    }
    const double size = extent(pts);
    const double rel = size > 0 ? std::max(0.0, test::max_outside(hull, pts)) / size : 0;
    if (rel > tally.worst_relative_outside) {
        tally.worst_relative_outside = rel;
        tally.worst_name = name;
    }
    // For information only: on nearly flat inputs two correct hulls may differ by points within
    // a tolerance of the boundary. Positions are compared, not indices: of duplicated points
    // each program may keep a different copy.
    if (hull.dimension < 2) return hull;  // nothing for Qhull to compare with
    const auto ref = hull.dimension == 2 ? qhull_hull_2d(dropped(pts, hull.dropped_axis))
                                         : qhull_hull(pts, kQhullOptions, false);
    if (!ref.ok)
        ++tally.qhull_failed;
    else if (positions(pts, ref.vertices) != positions(pts, hull.vertices)) {
        ++tally.qhull_differs;
        Tally::note(tally.differ_names, name + " (" + std::to_string(hull.vertices.size()) +
                                            " vs Qhull " + std::to_string(ref.vertices.size()) +
                                            ")");
    }
    return hull;
}

void record(const Tally& t, const std::string& prefix) {
    testing::Test::RecordProperty(prefix + "_inputs", t.inputs);
    testing::Test::RecordProperty(prefix + "_hulls", t.ok);
    testing::Test::RecordProperty(prefix + "_lower_dimension", t.lower);
    testing::Test::RecordProperty(prefix + "_failed", t.failed);
    testing::Test::RecordProperty(prefix + "_qhull_differs", t.qhull_differs);
    std::ostringstream worst;
    worst << t.worst_relative_outside;
    testing::Test::RecordProperty(prefix + "_worst_relative_outside", worst.str());
}

TEST(Corpus, Cases) {
    const fs::path dir = kCorpus / "cases";
    if (!fs::is_directory(dir)) GTEST_SKIP() << "no corpus at " << dir << " (see shared/corpus)";
    std::vector<fs::path> files;
    for (const auto& entry : fs::directory_iterator(dir)) {
        const auto ext = entry.path().extension();
        if (ext == ".xyz" || ext == ".xy") files.push_back(entry.path());
    }
    std::sort(files.begin(), files.end());
    ASSERT_FALSE(files.empty()) << "no *.xyz or *.xy files in " << dir;

    Tally tally;
    for (const fs::path& file : files) {
        std::vector<Vec3> pts;
        std::string error;
        ASSERT_TRUE(read_text_points(file, file.extension() == ".xy" ? 2 : 3, pts, error)) << error;
        const std::string name = file.filename().string();
        SCOPED_TRACE(name);
        const Hull hull = check_input(pts, name, tally);
        // Several of these broke when the origin was outside the hull: run them moved too.
        std::vector<Vec3> moved = pts;
        for (Vec3& p : moved) p.z += 5;
        const Hull moved_hull = check_input(moved, name + " +(0,0,5)", tally);

        // The cases whose answer is known exactly.
        if (name == "qh3d_38_cube24dups.xyz") {
            for (const Hull* h : {&hull, &moved_hull}) {
                EXPECT_EQ(h->vertices.size(), 8u);
                EXPECT_EQ(h->faces.size(), 6u);
                EXPECT_EQ(h->edge_count(), 12u);
            }
        }
        if (name == "jolt_s03_pyramid5.xyz") {  // square base and apex
            for (const Hull* h : {&hull, &moved_hull}) {
                EXPECT_EQ(h->vertices.size(), 5u);
                EXPECT_EQ(h->faces.size(), 5u);
                EXPECT_EQ(h->edge_count(), 8u);
            }
        }
    }
    tally.print("cases");
    EXPECT_EQ(tally.failed, 0) << "cases failed (the first " << kShownFailures << " are shown)";
    record(tally, "cases");
}

TEST(Corpus, JoltClouds) {
    const fs::path file = kCorpus / "jolt" / "convex_hulls.bin";
    if (!fs::exists(file)) GTEST_SKIP() << "no corpus file " << file << " (see shared/corpus)";
    std::vector<std::vector<Vec3>> clouds;
    std::string error;
    ASSERT_TRUE(read_jolt(file, clouds, error)) << file << ": " << error;
    EXPECT_EQ(clouds.size(), 6755u) << "the corpus README promises 6,755 clouds";

    Tally tally;
    for (std::size_t i = 0; i < clouds.size(); ++i)
        check_input(clouds[i], "jolt cloud " + std::to_string(i), tally);
    tally.print("jolt");
    EXPECT_EQ(tally.failed, 0) << "clouds failed (the first " << kShownFailures << " are shown)";
    record(tally, "jolt");
}

}  // namespace
}  // namespace hullscope
