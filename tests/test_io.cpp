// Point readers, hull writers and the event stream as JSON.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <initializer_list>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <utility>
#include <variant>
#include <vector>

#include <sys/stat.h>

#include <nlohmann/json.hpp>

#include <unistd.h>

#include "hullscope/event_fields.hpp"
#include "hullscope/event_json.hpp"
#include "hullscope/hull_io.hpp"
#include "hullscope/output_file.hpp"
#include "hullscope/point_io.hpp"
#include "hullscope/quickhull.hpp"

using namespace hullscope;
using nlohmann::json;

namespace {

// The ReadError message for `text`, or "" when it parses.
std::string read_error(const std::string& text, const std::string& source = "t.txt") {
    try {
        parse_points(text, source);
    } catch (const ReadError& e) {
        return e.what();
    }
    return "";
}

#define EXPECT_READ_ERROR(text, where, reason)                       \
    do {                                                             \
        std::string message_ = read_error(text);                     \
        EXPECT_NE(message_.find(where), std::string::npos) << message_; \
        EXPECT_NE(message_.find(reason), std::string::npos) << message_; \
    } while (0)

std::filesystem::path temp_dir() {
    auto dir = std::filesystem::temp_directory_path() /
               ("hullscope_test_io_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
                "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir);
    return dir;
}

std::string slurp(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

// Newell's method: the polygon's normal from its vertices alone, robust for any planar polygon.
Vec3 newell_normal(const std::vector<Vec3>& poly) {
    Vec3 n;
    for (std::size_t i = 0; i < poly.size(); ++i) {
        Vec3 a = poly[i], b = poly[(i + 1) % poly.size()];
        n.x += (a.y - b.y) * (a.z + b.z);
        n.y += (a.z - b.z) * (a.x + b.x);
        n.z += (a.x - b.x) * (a.y + b.y);
    }
    return n;
}

// A hull put together by hand: planes from Newell, half-edges with twins found by endpoints.
Hull make_hull(std::vector<int> inputs, std::vector<Vec3> positions, std::vector<std::vector<int>> faces) {
    Hull hull;
    hull.vertices = std::move(inputs);
    hull.positions = std::move(positions);
    hull.tolerance = 1e-12;
    hull.iterations = 3;
    hull.merges = 2;
    std::map<std::pair<int, int>, int> by_ends;
    for (std::size_t f = 0; f < faces.size(); ++f) {
        HullFace face;
        face.vertices = faces[f];
        std::vector<Vec3> poly;
        for (int v : faces[f]) poly.push_back(hull.positions[v]);
        Vec3 n = newell_normal(poly);
        n = n * (1 / length(n));
        face.plane = {n, dot(n, poly[0])};
        int base = static_cast<int>(hull.edges.size());
        int k = static_cast<int>(faces[f].size());
        for (int i = 0; i < k; ++i) {
            hull.edges.push_back({faces[f][i], base + (i + 1) % k, kNone, static_cast<int>(f)});
            by_ends[{faces[f][i], faces[f][(i + 1) % k]}] = base + i;
        }
        hull.faces.push_back(face);
    }
    for (auto& e : hull.edges) e.twin = by_ends.at({hull.edges[e.next].vert, e.vert});
    return hull;
}

// A cube of side 0.1 at 1/3: coordinates that need all 17 digits to read back. Its vertices are
// input points 10..17, its faces quads.
Hull cube_hull() {
    std::vector<Vec3> p;
    for (int i = 0; i < 8; ++i)
        p.push_back(Vec3{double(i & 1), double((i >> 1) & 1), double(i >> 2)} * 0.1 +
                    Vec3{1.0 / 3, 1.0 / 3, 1.0 / 3});
    return make_hull({10, 11, 12, 13, 14, 15, 16, 17}, p,
                     {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}});
}

struct Off {
    std::vector<Vec3> vertices;
    std::vector<std::vector<int>> faces;
};

Off parse_off(const std::string& text) {
    std::istringstream in(text);
    std::string magic;
    std::size_t v = 0, f = 0, e = 0;
    in >> magic >> v >> f >> e;
    EXPECT_EQ(magic, "OFF");
    EXPECT_EQ(e, 0u);
    Off off;
    for (std::size_t i = 0; i < v; ++i) {
        // strtod, not >>: stream extraction may round differently from the text.
        std::string x, y, z;
        in >> x >> y >> z;
        off.vertices.push_back({std::strtod(x.c_str(), nullptr), std::strtod(y.c_str(), nullptr),
                                std::strtod(z.c_str(), nullptr)});
    }
    for (std::size_t i = 0; i < f; ++i) {
        std::size_t k = 0;
        in >> k;
        std::vector<int> face(k);
        for (auto& idx : face) in >> idx;
        off.faces.push_back(face);
    }
    EXPECT_FALSE(in.fail());
    std::string rest;
    in >> rest;
    EXPECT_TRUE(rest.empty()) << "trailing text: " << rest;
    return off;
}

// Every face of an OFF reads counter-clockwise from outside: Newell agrees with the plane.
void expect_ccw(const Off& off, const Hull& hull) {
    ASSERT_EQ(off.faces.size(), hull.faces.size());
    Vec3 center;  // inside a convex hull: the mean of its vertices
    for (Vec3 v : off.vertices) center += v * (1.0 / static_cast<double>(off.vertices.size()));
    for (std::size_t f = 0; f < off.faces.size(); ++f) {
        std::vector<Vec3> poly;
        for (int v : off.faces[f]) {
            ASSERT_GE(v, 0);
            ASSERT_LT(v, static_cast<int>(off.vertices.size()));
            poly.push_back(off.vertices[v]);
        }
        Vec3 n = newell_normal(poly);
        EXPECT_GT(dot(n, hull.faces[f].plane.normal), 0.5 * length(n)) << "face " << f;
        EXPECT_GT(dot(n, poly[0] - center), 0) << "face " << f << " faces inward";
    }
}

std::set<std::string> keys(const json& j) {
    std::set<std::string> out;
    for (auto it = j.begin(); it != j.end(); ++it) out.insert(it.key());
    return out;
}

}  // namespace

// ---- readers ------------------------------------------------------------------------------

TEST(ReadPoints, PlainWhitespace) {
    PointSet s = parse_points("0 0 0\n1 0 0\n0 1 0\n0 0 1\n", "t.txt");
    EXPECT_EQ(s.dimension, 3);
    EXPECT_EQ(s.source, "t.txt");
    ASSERT_EQ(s.points.size(), 4u);
    EXPECT_EQ(s.points[3], (Vec3{0, 0, 1}));
}

TEST(ReadPoints, PlainCommasCommentsBlankLinesCrlf) {
    PointSet s = parse_points("# x, y, z\n\n1, 2, 3\n4,5,6   # trailing comment\r\n\t7 ,8, 9\r\n  \n", "t");
    ASSERT_EQ(s.points.size(), 3u);
    EXPECT_EQ(s.points[0], (Vec3{1, 2, 3}));
    EXPECT_EQ(s.points[1], (Vec3{4, 5, 6}));
    EXPECT_EQ(s.points[2], (Vec3{7, 8, 9}));
}

TEST(ReadPoints, AnEmptyFieldIsAnErrorNotASeparator) {
    // "0,,0,,0" read as three numbers would shift a CSV's columns without a word.
    EXPECT_READ_ERROR("0,,0,,0\n1,0,0\n", "t.txt:1: ", "an empty field (a comma with no number before it)");
    EXPECT_READ_ERROR("0,0,0\n1,0 , ,0\n", "t.txt:2: ", "an empty field (a comma with no number before it)");
    EXPECT_READ_ERROR(",1,2,3\n", "t.txt:1: ", "an empty field (a comma with no number before it)");
    EXPECT_READ_ERROR("1,2,3,\n", "t.txt:1: ", "an empty field (the line ends with a comma)");
    EXPECT_READ_ERROR("3\n1\n1,,2,3\n", "t.txt:3: ", "an empty field");
    // Spaces around commas are fine.
    EXPECT_EQ(parse_points("1 , 2 ,3\n4,\t5, 6\n", "t").points.size(), 2u);
}

TEST(ReadPoints, NoFinalNewlineAndByteOrderMark) {
    PointSet s = parse_points("\xEF\xBB\xBF" "1 2 3\n4 5 6", "t");
    ASSERT_EQ(s.points.size(), 2u);
    EXPECT_EQ(s.points[1], (Vec3{4, 5, 6}));
}

TEST(ReadPoints, Plain2D) {
    PointSet s = parse_points("1 2\n3,4\n", "t");
    EXPECT_EQ(s.dimension, 2);
    ASSERT_EQ(s.points.size(), 2u);
    EXPECT_EQ(s.points[1], (Vec3{3, 4, 0}));
}

TEST(ReadPoints, NumbersRoundTripExactly) {
    PointSet s = parse_points("0.1 -1e-300 2.5E+10\n+7 .5 -0.\n1e-320 1 1\n", "t");
    ASSERT_EQ(s.points.size(), 3u);
    EXPECT_EQ(s.points[0].x, 0.1);
    EXPECT_EQ(s.points[0].y, -1e-300);
    EXPECT_EQ(s.points[0].z, 2.5e10);
    EXPECT_EQ(s.points[1], (Vec3{7, 0.5, 0}));
    EXPECT_EQ(s.points[2].x, 1e-320);  // subnormal: read, not refused
}

TEST(ReadPoints, RboxOutputWithComment) {
    // Verbatim `rbox 5 D3` output, trailing spaces included.
    PointSet s = parse_points("3 rbox 5 D3\n5\n"
                              "-0.3362074101680959 0.3620560233127847 0.0755770714726085 \n"
                              "0.2238357357902785 0.007205762441461649 0.1072453843497162 \n"
                              "0.473170013607638 -0.4315889127846704 0.285142292999795 \n"
                              "0.38651230315353 0.1122721634919496 -0.04175298245786968 \n"
                              "0.2576202445268819 -0.176556165960204 -0.3794838244835695 \n",
                              "rbox");
    EXPECT_EQ(s.dimension, 3);
    ASSERT_EQ(s.points.size(), 5u);
    EXPECT_EQ(s.points[0].x, -0.3362074101680959);
    EXPECT_EQ(s.points[4].z, -0.3794838244835695);
}

TEST(ReadPoints, QhullFormat2DAndBareHeader) {
    PointSet s = parse_points("2 rbox 3 D2\n3\n0.5 0.25\n-1 2\n3 4\n", "t");
    EXPECT_EQ(s.dimension, 2);
    ASSERT_EQ(s.points.size(), 3u);
    EXPECT_EQ(s.points[0], (Vec3{0.5, 0.25, 0}));

    PointSet bare = parse_points("3\n2\n1 2 3\n4 5 6\n", "t");
    EXPECT_EQ(bare.dimension, 3);
    EXPECT_EQ(bare.points.size(), 2u);

    PointSet none = parse_points("3\n0\n", "t");  // a valid, empty point set
    EXPECT_TRUE(none.points.empty());
}

TEST(ReadPoints, CommittedFiles) {
    PointSet cube = read_points(HULLSCOPE_TEST_DATA_DIR "/cube8.xyz");
    EXPECT_EQ(cube.points.size(), 12u);
    EXPECT_EQ(cube.dimension, 3);
    PointSet oct = read_points(HULLSCOPE_TEST_DATA_DIR "/octahedron.qhull");
    EXPECT_EQ(oct.points.size(), 9u);
    EXPECT_EQ(oct.points[5], (Vec3{0, 0, -1}));
    EXPECT_EQ(oct.source, HULLSCOPE_TEST_DATA_DIR "/octahedron.qhull");
}

TEST(ReadPoints, FuzzReproducersAreQhullFiles) {
    // tests/data/fuzz: the hull fuzzer's findings, kept as qhull files with a comment header.
    int files = 0;
    for (const auto& entry : std::filesystem::directory_iterator(HULLSCOPE_TEST_DATA_DIR "/fuzz")) {
        if (entry.path().extension() != ".txt") continue;
        PointSet s = read_points(entry.path().string());
        EXPECT_EQ(s.dimension, 3) << entry.path();
        EXPECT_GE(s.points.size(), 3u) << entry.path();
        ++files;
    }
    EXPECT_GT(files, 0);
}

TEST(ReadPoints, ManyPointsRoundTrip) {
    std::string text;
    std::vector<Vec3> expected;
    char buf[128];
    for (int i = 0; i < 100000; ++i) {
        Vec3 p{i * 0.1, -i / 3.0, 1e-5 * i * i};
        expected.push_back(p);
        std::snprintf(buf, sizeof buf, "%.17g,%.17g,%.17g\n", p.x, p.y, p.z);
        text += buf;
    }
    PointSet s = parse_points(text, "big");
    ASSERT_EQ(s.points.size(), expected.size());
    for (std::size_t i = 0; i < expected.size(); ++i) ASSERT_EQ(s.points[i], expected[i]) << i;
}

TEST(ReadPoints, SixColumnsArePointsWithNormals) {
    // CGAL's .xyz / .pwn: "x y z nx ny nz"; the point is kept, the normal dropped.
    PointSet s = parse_points("# points with normals\n"
                              "-0.708819 0.473145 0.631157 -0.339610 0.062178 0.938509 \n"
                              "0.1, -1e-300, 2.5E+10, 0, 0, 1\r\n"
                              "\n"
                              "+7\t.5 -0. 1e-320 -1 0   # a normal may be any finite numbers\n"
                              "1 2 3 0 0 1e300\n",
                              "pts.pwn");
    EXPECT_EQ(s.dimension, 3);
    EXPECT_EQ(s.source, "pts.pwn");
    ASSERT_EQ(s.points.size(), 4u);
    EXPECT_EQ(s.points[0], (Vec3{-0.708819, 0.473145, 0.631157}));
    EXPECT_EQ(s.points[1], (Vec3{0.1, -1e-300, 2.5e10}));
    EXPECT_EQ(s.points[2], (Vec3{7, 0.5, 0}));
    EXPECT_EQ(s.points[3], (Vec3{1, 2, 3}));
    // A normal that is not finite is a broken line, not one to skip over.
    EXPECT_READ_ERROR("0 0 0 0 0 1\n1 0 0 nan 0 1\n", "t.txt:2: ", "normal component 1 is 'nan': not finite");
    EXPECT_READ_ERROR("0 0 0 0 0 1\n1 0 0 0 0 1e999\n", "t.txt:2: ", "normal component 3 is '1e999': not finite");
    EXPECT_READ_ERROR("0 0 0 0 inf 1\n", "t.txt:1: ", "normal component 2 is 'inf': not finite");
    // From a file named .xyz or .pwn (chosen by content), and a hull of it.
    auto dir = temp_dir();
    std::string text;
    for (Vec3 p : std::vector<Vec3>{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0.1, 0.1, 0.1}})
        text += std::to_string(p.x) + " " + std::to_string(p.y) + " " + std::to_string(p.z) + " 0.57735 0.57735 0.57735\n";
    std::ofstream(dir / "n.pwn") << text;
    std::ofstream(dir / "n.xyz") << text;
    for (const char* name : {"n.pwn", "n.xyz"}) {
        PointSet f = read_points((dir / name).string());
        ASSERT_EQ(f.points.size(), 5u) << name;
        EXPECT_EQ(f.points[4], (Vec3{0.1, 0.1, 0.1})) << name;
        Hull hull = QuickHull3D().build(f.points);
        ASSERT_EQ(hull.status, HullStatus::Ok) << name;
        EXPECT_EQ(hull.vertices.size(), 4u) << name;
    }
    std::filesystem::remove_all(dir);
}

TEST(ReadErrors, SixColumnsMustBeSixEverywhere) {
    EXPECT_READ_ERROR("1 2 3 0 0 1\n4 5 6\n", "t.txt:2:", "found 3 numbers but line 1 has 6 (x y z and a normal)");
    EXPECT_READ_ERROR("1 2 3 0 0 1\n4 5 6 0 0 1 7\n", "t.txt:2:", "found 7 numbers but line 1 has 6");
    EXPECT_READ_ERROR("1 2 3\n4 5 6 0 0 1\n", "t.txt:2:", "found 6 coordinates but line 1 has 3");
    EXPECT_READ_ERROR("1 2 3 0 0 1\n4 5 6 0 x 1\n", "t.txt:2:", "'x' is not a number");
    EXPECT_READ_ERROR("1 2 3 0 0 y\n", "t.txt:1:", "'y' is not a number");
    EXPECT_READ_ERROR("1 2 3 0 0 1\n4 nan 6 0 0 1\n", "t.txt:2:", "coordinate 2 is 'nan': not finite");
    EXPECT_READ_ERROR("1 2 3 0 0 1\n4 5 1e999 0 0 1\n", "t.txt:2:", "coordinate 3 is '1e999': not finite");
    // Other counts stay errors: 5, 7, and 9 (CGAL's triangle soups, three points a line).
    for (const char* line : {"1 2 3 4 5\n", "2 0 0 0 1 1 1\n", "1 2 3 4 5 6 7 8 9\n"})
        EXPECT_READ_ERROR(line, "t.txt:1:", "expected 2 or 3 coordinates, or 6 numbers (x y z and a normal), found");
}

// ---- reader errors: each names the source, the line and the problem -------------------------

TEST(ReadErrors, MissingFileAndDirectory) {
    try {
        read_points("/no/such/dir/points.txt");
        FAIL() << "no error";
    } catch (const ReadError& e) {
        std::string m = e.what();
        EXPECT_NE(m.find("/no/such/dir/points.txt"), std::string::npos) << m;
        EXPECT_NE(m.find("No such file"), std::string::npos) << m;
    }
    auto dir = temp_dir();
    try {
        read_points(dir.string());
        FAIL() << "no error";
    } catch (const ReadError& e) {
        std::string m = e.what();
        EXPECT_NE(m.find(dir.string()), std::string::npos) << m;
        EXPECT_NE(m.find("cannot read"), std::string::npos) << m;
    }
    std::filesystem::remove_all(dir);
}

TEST(ReadErrors, EmptyOrOnlyComments) {
    EXPECT_READ_ERROR("", "t.txt", "empty");
    EXPECT_READ_ERROR("# nothing\n\n   \n", "t.txt", "no points");
    auto dir = temp_dir();
    std::ofstream(dir / "empty.xyz").close();
    try {
        read_points((dir / "empty.xyz").string());
        FAIL() << "no error";
    } catch (const ReadError& e) {
        EXPECT_NE(std::string(e.what()).find("empty.xyz: the input is empty"), std::string::npos) << e.what();
    }
    std::filesystem::remove_all(dir);
}

TEST(ReadErrors, MalformedNumber) {
    EXPECT_READ_ERROR("1 2 3\n1.2.3 0 0\n", "t.txt:2:", "'1.2.3' is not a number");
    EXPECT_READ_ERROR("1 2 3\n1 2 3x\n", "t.txt:2:", "'3x' is not a number");
    EXPECT_READ_ERROR("x,y,z\n1,2,3\n", "t.txt:1:", "'x' is not a number");
    // Line numbers count comment and blank lines too.
    EXPECT_READ_ERROR("# c\n\n1 2 3\n\n1 2 abc # c\n", "t.txt:5:", "'abc' is not a number");
    // Binary junk is escaped in the message, not copied raw.
    EXPECT_READ_ERROR(std::string("1 2 3\n\x01\x02\xff 0 0\n"), "t.txt:2:", "'\\x01\\x02\\xff' is not a number");
}

TEST(ReadErrors, NotFinite) {
    EXPECT_READ_ERROR("1 2 3\n0 nan 0\n", "t.txt:2:", "coordinate 2 is 'nan': not finite");
    EXPECT_READ_ERROR("1 2 3\n0 0 -inf\n", "t.txt:2:", "coordinate 3 is '-inf': not finite");
    EXPECT_READ_ERROR("1e999 2 3\n", "t.txt:1:", "coordinate 1 is '1e999': not finite");
    EXPECT_READ_ERROR("3 rbox\n1\nNaN 0 0\n", "t.txt:3:", "not finite");
}

TEST(ReadErrors, WrongNumberOfCoordinates) {
    EXPECT_READ_ERROR("1 2 3\n4 5\n", "t.txt:2:", "found 2 coordinates but line 1 has 3");
    EXPECT_READ_ERROR("1 2\n4 5 6\n", "t.txt:2:", "found 3 coordinates but line 1 has 2");
    EXPECT_READ_ERROR("1 2 3 4\n", "t.txt:1:", "expected 2 or 3 coordinates, or 6 numbers (x y z and a normal), found 4");
    EXPECT_READ_ERROR("3 rbox 2 D3\n2\n0 0 0\n1 1\n", "t.txt:4:", "expected 3 coordinates, found 2");
    EXPECT_READ_ERROR("2\n1\n0 0 0\n", "t.txt:3:", "expected 2 coordinates, found 3");
}

TEST(ReadErrors, HeaderCountMismatch) {
    EXPECT_READ_ERROR("3 rbox 1000 D3\n1000\n0 0 0\n1 1 1\n", "t.txt:2:",
                      "header says 1000 points but the file holds 2");
    EXPECT_READ_ERROR("3\n1\n0 0 0\n1 1 1\n\n2 2 2\n", "t.txt:4:", "header says 1 point but the file holds 3");
    EXPECT_READ_ERROR("3 rbox\n", "t.txt:1:", "point count is missing");
    EXPECT_READ_ERROR("3\n-5\n", "t.txt:2:", "expected the point count");
    EXPECT_READ_ERROR("3\n1 2 3\n", "t.txt:2:", "expected the point count");
}

TEST(ReadErrors, HugeHeaderCountDoesNotAllocate) {
    // A lying header must give a ReadError, not a bad_alloc or a long wait.
    EXPECT_READ_ERROR("3\n1000000000\n0 0 0\n", "t.txt:2:", "header says 1000000000 points but the file holds 1");
    EXPECT_READ_ERROR("3\n999999999999999999\n0 0 0\n", "t.txt:2:", "the file holds 1");
}

TEST(ReadErrors, UnsupportedDimension) {
    EXPECT_READ_ERROR("4\n1\n1 2 3 4\n", "t.txt:1:", "dimension 4 is not supported");
    EXPECT_READ_ERROR("1 rbox\n1\n5\n", "t.txt:1:", "dimension 1 is not supported");
    EXPECT_READ_ERROR("5\n", "t.txt:1:", "dimension 5 is not supported");
}

// ---- OFF, OBJ and PLY readers -------------------------------------------------------------------

namespace {

// The ReadError message for `data` read as `format`, or "" when it parses.
std::string format_error(const std::string& data, PointFormat format, const std::string& source = "t") {
    try {
        parse_points(data, source, format);
    } catch (const ReadError& e) {
        return e.what();
    }
    return "";
}

#define EXPECT_FORMAT_ERROR(data, format, ...)                                       \
    do {                                                                             \
        std::string message_ = format_error(data, format);                           \
        for (const std::string& part_ : std::initializer_list<std::string>{__VA_ARGS__}) \
            EXPECT_NE(message_.find(part_), std::string::npos) << part_ << " not in: " << message_; \
    } while (0)

// Appends v's bytes, little-endian (the test hosts are).
template <class T>
void put(std::string& s, T v) {
    char b[sizeof(T)];
    std::memcpy(b, &v, sizeof v);
    s.append(b, sizeof v);
}

const std::vector<Vec3> kCube = {{-1, -1, -1}, {1, -1, -1}, {-1, 1, -1}, {1, 1, -1},
                                 {-1, -1, 1},  {1, -1, 1},  {-1, 1, 1},  {1, 1, 1}};

// "ply\nformat binary_little_endian 1.0\nelement vertex N\n" + three float properties.
std::string ply_float_header(long long n, const std::string& more = "") {
    return "ply\nformat binary_little_endian 1.0\nelement vertex " + std::to_string(n) +
           "\nproperty float x\nproperty float y\nproperty float z\n" + more + "end_header\n";
}

}  // namespace

TEST(ReadOff, CubeWithCommentsAndFaces) {
    std::string text = "# made by hand\nOFF\n# counts next\n8 6 12\n";
    for (Vec3 p : kCube) text += std::to_string(p.x) + " " + std::to_string(p.y) + " " + std::to_string(p.z) + "\n";
    text += "4 0 2 3 1\n4 4 5 7 6\n4 0 1 5 4\n4 2 6 7 3\n4 0 4 6 2\n4 1 3 7 5\n";
    PointSet s = parse_points(text, "c.off");  // by content
    EXPECT_EQ(s.dimension, 3);
    EXPECT_EQ(s.source, "c.off");
    EXPECT_EQ(s.points, kCube);
    EXPECT_EQ(parse_points(text, "c", PointFormat::Off).points, kCube);  // forced
}

TEST(ReadOff, CountLayouts) {
    // Counts on the header line; the edge count left out; numbers that need every digit.
    PointSet s = parse_points("OFF 2 0 0\n0.1 -1e-300 2.5E+10\n+7 .5 -0.\n", "t");
    ASSERT_EQ(s.points.size(), 2u);
    EXPECT_EQ(s.points[0], (Vec3{0.1, -1e-300, 2.5e10}));
    EXPECT_EQ(s.points[1], (Vec3{7, 0.5, 0}));
    EXPECT_EQ(parse_points("OFF\n3 1\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", "t").points.size(), 3u);
    EXPECT_EQ(parse_points("OFF\n0 0 0\n", "t").points.size(), 0u);
    EXPECT_EQ(parse_points("OFF\r\n1 0 0\r\n1 2 3\r\n", "t").points, (std::vector<Vec3>{{1, 2, 3}}));
}

TEST(ReadOff, VariantsSkipExtraNumbers) {
    // COFF: RGB or RGBA after x y z; NOFF: a normal; STCNOFF: texture, colour and normal.
    PointSet c = parse_points("COFF\n2 0 0\n1 2 3 255 0 0 255\n4 5 6 0.5 0.5 0.5\n", "t");
    EXPECT_EQ(c.points, (std::vector<Vec3>{{1, 2, 3}, {4, 5, 6}}));
    PointSet n = parse_points("NOFF\n1 0 0\n1 2 3 0 0 1\n", "t");
    EXPECT_EQ(n.points, (std::vector<Vec3>{{1, 2, 3}}));
    PointSet all = parse_points("STCNOFF\n1 0 0\n1 2 3 0 0 1 1 1 1 1 0.5 0.5\n", "t");
    EXPECT_EQ(all.points, (std::vector<Vec3>{{1, 2, 3}}));
    PointSet dims = parse_points("nOFF\n3\n1 0 0\n1 2 3\n", "t");  // a dimension line, 3
    EXPECT_EQ(dims.points, (std::vector<Vec3>{{1, 2, 3}}));
}

TEST(ReadOff, Errors) {
    const auto Off = PointFormat::Detect;
    std::string body;
    for (int i = 0; i < 998; ++i) body += "1 2 3\n";
    EXPECT_FORMAT_ERROR("OFF\n1000 0 0\n" + body, Off, "t:2:", "header says 1000 vertices but the body holds 998");
    EXPECT_FORMAT_ERROR("OFF\n2 0 0\n1 2 3\n4 5 6\n7 8 9\n", Off, "t:2:", "header says 2 vertices and no faces but the body holds 3 lines");
    // A vertex missing: the faces would be read as vertices, but the lines do not add up.
    EXPECT_FORMAT_ERROR("OFF\n4 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", Off, "t:2:",
                        "header says 4 vertices and 1 face (5 lines) but the body holds 4");
    EXPECT_FORMAT_ERROR("OFF\n2 0 0\n1 2 3\n# c\n4 nan 6\n", Off, "t:5:", "coordinate 2 is 'nan': not finite");
    EXPECT_FORMAT_ERROR("OFF\n2 0 0\n1 2 3\n4 5 -inf\n", Off, "t:4:", "coordinate 3 is '-inf': not finite");
    EXPECT_FORMAT_ERROR("OFF\n1 0 0\n1 2.x 3\n", Off, "t:3:", "'2.x' is not a number");
    EXPECT_FORMAT_ERROR("OFF\n1 0 0\n1 2\n", Off, "t:3:", "expected 3 coordinates, found 2");
    EXPECT_FORMAT_ERROR("OFF\n", Off, "t:1:", "the vertex count is missing");
    EXPECT_FORMAT_ERROR("OFF\n8\n", Off, "t:2:", "the face count is missing");
    EXPECT_FORMAT_ERROR("OFF\n-8 6 0\n", Off, "t:2:", "expected the vertex count, found '-8'");
    EXPECT_FORMAT_ERROR("OFF\n8 6 0 x\n", Off, "t:2:", "unexpected 'x' after the counts");
    EXPECT_FORMAT_ERROR("OFF BINARY\n", Off, "t:1:", "binary OFF", "not supported");
    EXPECT_FORMAT_ERROR("4OFF\n1 0 0\n1 2 3 4\n", Off, "t:1:", "'4OFF' (4-D vertices) is not supported");
    EXPECT_FORMAT_ERROR("nOFF\n4\n1 0 0\n1 2 3 4\n", Off, "t:2:", "dimension 4 is not supported");
    EXPECT_FORMAT_ERROR("1 2 3\n", PointFormat::Off, "t:1:", "expected the OFF header", "'1'");
    EXPECT_FORMAT_ERROR("", PointFormat::Off, "t: the input is empty");
}

TEST(ReadOff, HugeHeaderCountDoesNotAllocate) {
    EXPECT_FORMAT_ERROR("OFF\n1000000000 0 0\n0 0 0\n", PointFormat::Detect, "t:2:",
                        "header says 1000000000 vertices but the body holds 1");
    EXPECT_FORMAT_ERROR("OFF\n999999999999999999 0 0\n0 0 0\n", PointFormat::Detect, "the body holds 1");
    // Counts whose sum passes 2^63: no overflow (UBSan would stop here), and a message that
    // does not print a negative number of lines.
    EXPECT_FORMAT_ERROR("OFF\n4 9223372036854775807 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n", PointFormat::Detect, "t:2:",
                        "header says 4 vertices and 9223372036854775807 faces (more than 9223372036854775806 lines) "
                        "but the body holds 4");
}

TEST(ReadObj, VerticesOnlyEverythingElseIgnored) {
    std::string text = "# comment\nmtllib m.mtl\no thing\ng part\n"
                       "v 1 2 3\n"
                       "vt 0.5 0.5\nvn 0 0 1\n"
                       "v\t-4 5e-1 6 1.0   # with w and a comment\n"
                       "  v 7 8 9 0.1 0.2 0.3\n"  // vertex colours after x y z
                       "usemtl red\ns 1\nf 1/1/1 2/1/1 3/1/1\nl 1 2\np 3\n"
                       "v 0.1 -1e-300 2.5E+10\r\n";
    PointSet s = parse_points(text, "t");
    EXPECT_EQ(s.dimension, 3);
    EXPECT_EQ(s.points, (std::vector<Vec3>{{1, 2, 3}, {-4, 0.5, 6}, {7, 8, 9}, {0.1, -1e-300, 2.5e10}}));
    EXPECT_EQ(parse_points("v 1 2 3\nf 1 1 1\n", "t").points.size(), 1u);           // "v " first
    EXPECT_EQ(parse_points("# c\n\no x\nv 1 2 3\n", "t").points.size(), 1u);        // "o" first
    EXPECT_EQ(parse_points("vn 0 0 1\nv 1 2 3\n", "t", PointFormat::Obj).points.size(), 1u);
}

TEST(ReadObj, Errors) {
    const auto Obj = PointFormat::Detect;
    EXPECT_FORMAT_ERROR("v 1 2 3\n\nv 1 2\n", Obj, "t:3:", "a 'v' line needs 3 coordinates, found 2");
    EXPECT_FORMAT_ERROR("v 1 2 3\nv 1 NaN 3\n", Obj, "t:2:", "coordinate 2 is 'NaN': not finite");
    EXPECT_FORMAT_ERROR("v 1 2 3\nv 1 2 z\n", Obj, "t:2:", "'z' is not a number");
    EXPECT_FORMAT_ERROR("o empty\nf 1 2 3\n", Obj, "t: no vertices");
    EXPECT_FORMAT_ERROR("1 2 3\n", PointFormat::Obj, "t: no vertices");
}

TEST(ReadPly, AsciiColumnsInAnyOrderWithFaces) {
    std::string text = "ply\r\nformat ascii 1.0\r\ncomment hi\r\nobj_info by hand\r\n"
                       "element vertex 3\r\nproperty uchar red\r\nproperty float32 z\r\nproperty double x\r\n"
                       "property int tag\r\nproperty float y\r\n"
                       "element face 1\r\nproperty list uchar int vertex_indices\r\nend_header\r\n"
                       "255 3 1 -7 2\r\n0 6 4 8 5\r\n1 2.5E+10 0.1 9 -1e-300\r\n3 0 1 2\r\n";
    PointSet s = parse_points(text, "t");
    EXPECT_EQ(s.dimension, 3);
    EXPECT_EQ(s.points, (std::vector<Vec3>{{1, 2, 3}, {4, 5, 6}, {0.1, -1e-300, 2.5e10}}));
}

TEST(ReadPly, AsciiElementBeforeVertices) {
    std::string text = "ply\nformat ascii 1.0\nelement camera 2\nproperty list uchar float k\n"
                       "element vertex 1\nproperty float x\nproperty float y\nproperty float z\nend_header\n"
                       "2 1 1\n0\n1 2 3\n";
    EXPECT_EQ(parse_points(text, "t").points, (std::vector<Vec3>{{1, 2, 3}}));
}

TEST(ReadPly, AsciiErrors) {
    const auto Ply = PointFormat::Detect;
    std::string h = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n";
    EXPECT_FORMAT_ERROR(h + "end_header\n1 2 3\n4 5 6\n", Ply, "t:3:", "header says 3 vertices but the body holds 2");
    EXPECT_FORMAT_ERROR(h + "end_header\n1 2 3\n4 5 6\n7 8 9\n1 1 1\n", Ply, "t:3:",
                        "header says 3 vertices but the body holds 4 lines");
    EXPECT_FORMAT_ERROR(h + "element face 2\nproperty list uchar int v\nend_header\n1 2 3\n4 5 6\n7 8 9\n3 0 1 2\n",
                        Ply, "t:3:", "header says 3 vertices then 2 faces (5 lines) but the body holds 4");
    EXPECT_FORMAT_ERROR(h + "end_header\n1 2 3\n4 nan 6\n7 8 9\n", Ply, "t:9:", "coordinate 2 is 'nan': not finite");
    EXPECT_FORMAT_ERROR(h + "end_header\n1 2 3\n4 5 6 7\n7 8 9\n", Ply, "t:9:",
                        "expected 3 values (the vertex properties), found 4");
    EXPECT_FORMAT_ERROR(h + "end_header\n1 2 3\n4 5 6\n7 8 9e\n", Ply, "t:10:", "'9e' is not a number");
    EXPECT_FORMAT_ERROR("ply\nformat ascii 1.0\nelement face 1\nproperty list uchar int v\nend_header\n3 0 1 2\n",
                        Ply, "t:5:", "no 'vertex' element");
}

TEST(ReadPly, BinaryEveryScalarTypeAroundDoubleAndFloatCoordinates) {
    std::string ply = "ply\nformat binary_little_endian 1.0\ncomment all types\n"
                      "element camera 1\nproperty float f\nproperty list uchar int ids\n"
                      "element vertex 2\n"
                      "property char a\nproperty double x\nproperty uchar b\nproperty float y\n"
                      "property short c\nproperty ushort d\nproperty float64 z\nproperty int e\n"
                      "property uint f\nproperty int8 g\nproperty uint8 h\nproperty int16 i\n"
                      "property uint16 j\nproperty int32 k\nproperty uint32 l\nproperty float32 m\n"
                      "element face 1\nproperty list int short vertex_indices\nend_header\n";
    put(ply, 1.5f);
    put(ply, std::uint8_t{2});
    put(ply, std::int32_t{7});
    put(ply, std::int32_t{8});
    const Vec3 in[2] = {{0.1, 0, -1e-300}, {1.0 / 3, 0, 2.5e10}};
    const float ys[2] = {0.1f, -3.25f};
    for (int i = 0; i < 2; ++i) {
        put(ply, std::int8_t{-1});
        put(ply, in[i].x);
        put(ply, std::uint8_t{255});
        put(ply, ys[i]);
        put(ply, std::int16_t{-2});
        put(ply, std::uint16_t{65535});
        put(ply, in[i].z);
        put(ply, std::int32_t{-3});
        put(ply, std::uint32_t{4000000000u});
        put(ply, std::int8_t{-4});
        put(ply, std::uint8_t{5});
        put(ply, std::int16_t{-6});
        put(ply, std::uint16_t{7});
        put(ply, std::int32_t{-8});
        put(ply, std::uint32_t{9});
        put(ply, 1e30f);
    }
    put(ply, std::int32_t{3});
    for (std::int16_t v : {0, 1, 0}) put(ply, v);
    PointSet s = parse_points(ply, "b");  // by content, as from standard input
    ASSERT_EQ(s.points.size(), 2u);
    EXPECT_EQ(s.points[0], (Vec3{0.1, double(0.1f), -1e-300}));  // the float widened, not rounded again
    EXPECT_EQ(s.points[1], (Vec3{1.0 / 3, -3.25, 2.5e10}));
    EXPECT_EQ(parse_points(ply, "b.ply", PointFormat::Ply).points, s.points);
}

TEST(ReadPly, BinaryErrors) {
    const auto Ply = PointFormat::Detect;
    // 1000 vertices of 12 bytes promised, 400 bytes of them missing.
    std::string header = ply_float_header(1000);
    std::string ply = header + std::string(1000 * 12 - 400, '\0');
    std::string at = "t: byte " + std::to_string(ply.size()) + ":";
    EXPECT_FORMAT_ERROR(ply, Ply, at,
                        "binary body ends at byte " + std::to_string(ply.size()) + ", 400 bytes short of 1000 vertices");

    // A NaN in vertex 2's z, an infinity in vertex 1's x: named with their byte offsets.
    std::string nan = ply_float_header(2);
    std::size_t body = nan.size();
    for (float v : {1.f, 2.f, 3.f, 4.f, 5.f, std::numeric_limits<float>::quiet_NaN()}) put(nan, v);
    EXPECT_FORMAT_ERROR(nan, Ply, "t: byte " + std::to_string(body + 20) + ":",
                        "vertex 2 coordinate 3 is nan: not finite");
    std::string inf = ply_float_header(1);
    for (float v : {-std::numeric_limits<float>::infinity(), 2.f, 3.f}) put(inf, v);
    EXPECT_FORMAT_ERROR(inf, Ply, "t: byte " + std::to_string(inf.size() - 12) + ":",
                        "vertex 1 coordinate 1 is -inf: not finite");

    // Faces after the vertices are stepped over; cut short, they say where.
    std::string faces = ply_float_header(1, "element face 2\nproperty list uchar int vertex_indices\n");
    for (float v : {1.f, 2.f, 3.f}) put(faces, v);
    put(faces, std::uint8_t{3});
    for (std::int32_t v : {0, 0, 0}) put(faces, v);
    EXPECT_EQ(format_error(faces + std::string(13, '\0'), Ply), "");
    EXPECT_FORMAT_ERROR(faces, Ply, "t: byte " + std::to_string(faces.size()) + ":",
                        "binary body ends at byte", "inside face 2 of 2");
    faces += '\x05';  // 5 indices, none of them there
    EXPECT_FORMAT_ERROR(faces, Ply, "inside face 2 of 2");
    std::string negative = ply_float_header(1, "element face 1\nproperty list char int vertex_indices\n");
    for (float v : {1.f, 2.f, 3.f}) put(negative, v);
    put(negative, std::int8_t{-1});
    EXPECT_FORMAT_ERROR(negative, Ply, "t: byte " + std::to_string(negative.size() - 1) + ":",
                        "a negative list count in face 1");
}

TEST(ReadPly, HugeHeaderCountDoesNotAllocate) {
    std::string ply = ply_float_header(1000000000) + std::string(12, '\0');
    EXPECT_FORMAT_ERROR(ply, PointFormat::Detect, "t: byte 136: binary body ends at byte 136, 11999999988 bytes short of 1000000000 vertices");
    EXPECT_FORMAT_ERROR(ply_float_header(999999999999999999) + std::string(12, '\0'), PointFormat::Detect,
                        "11999999999999999976 bytes short of 999999999999999999 vertices");
    std::string ascii = "ply\nformat ascii 1.0\nelement vertex 1000000000\nproperty float x\nproperty float y\n"
                        "property float z\nend_header\n1 2 3\n";
    EXPECT_FORMAT_ERROR(ascii, PointFormat::Detect, "t:3:", "header says 1000000000 vertices but the body holds 1");
    std::string twice = "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
                        "property float z\nelement a 9000000000000000000\nproperty int q\n"
                        "element b 9000000000000000000\nproperty int q\nend_header\n1 2 3\n";
    EXPECT_FORMAT_ERROR(twice, PointFormat::Detect, "t:3:",
                        "then 9000000000000000000 as and 9000000000000000000 bs (more than 9223372036854775806 lines)");
}

TEST(ReadPly, UnsupportedVariants) {
    const auto Ply = PointFormat::Detect;
    std::string xyz = "element vertex 1\nproperty float x\nproperty float y\nproperty float z\nend_header\n";
    EXPECT_FORMAT_ERROR("ply\nformat binary_big_endian 1.0\n" + xyz, Ply, "t:2:",
                        "format binary_big_endian is not supported (only ascii and binary_little_endian)");
    EXPECT_FORMAT_ERROR("ply\nformat ascii 2.0\n" + xyz, Ply, "t:2:", "PLY version '2.0' is not supported");
    EXPECT_FORMAT_ERROR("ply\nformat utf8 1.0\n" + xyz, Ply, "t:2:", "unknown PLY format 'utf8'");
    EXPECT_FORMAT_ERROR("ply\n" + xyz, Ply, "t:6:", "no 'format' line");
    EXPECT_FORMAT_ERROR("ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n", Ply, "t:4:",
                        "the header ends without an 'end_header' line");
    EXPECT_FORMAT_ERROR("ply\nformat ascii 1.0\nelement vertex 1\nproperty list uchar float x\nproperty float y\n"
                        "property float z\nend_header\n1 1 2 3\n",
                        Ply, "t:4:", "list property 'x' in the vertex element is not supported");
    EXPECT_FORMAT_ERROR("ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty int y\n"
                        "property float z\nend_header\n1 2 3\n",
                        Ply, "t:5:", "vertex property 'y' is 'int': only float or double coordinates are supported");
    EXPECT_FORMAT_ERROR("ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
                        "end_header\n1 2\n",
                        Ply, "t:3:", "the vertex element has no 'z' property");
    EXPECT_FORMAT_ERROR("ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty half y\n", Ply,
                        "t:5:", "unknown property type 'half'");
    EXPECT_FORMAT_ERROR("ply\nformat ascii 1.0\nproperty float x\n", Ply, "t:3:", "a property before any element");
    EXPECT_FORMAT_ERROR("ply\nformat ascii 1.0\nelement vertex -1\n", Ply, "t:3:", "expected 'element NAME COUNT'");
    EXPECT_FORMAT_ERROR("ply\nformat ascii 1.0\nelement face 1\nproperty list float int v\n", Ply, "t:4:",
                        "must be an integer type");
    EXPECT_FORMAT_ERROR("ply\nformat ascii 1.0\nwhatever\n", Ply, "t:3:", "unknown PLY header line 'whatever'");
    EXPECT_FORMAT_ERROR("1 2 3\n", PointFormat::Ply, "t:1:", "expected 'ply' on the first line, found '1 2 3'");
}

TEST(ReadFormats, ChosenByExtensionThenContent) {
    EXPECT_EQ(format_for_path("a/b.off"), PointFormat::Off);
    EXPECT_EQ(format_for_path("B.OFF"), PointFormat::Off);
    EXPECT_EQ(format_for_path("x.Obj"), PointFormat::Obj);
    EXPECT_EQ(format_for_path("scan.PLY"), PointFormat::Ply);
    EXPECT_EQ(format_for_path("pts.xyz"), PointFormat::Detect);
    EXPECT_EQ(format_for_path("a.ply/points"), PointFormat::Detect);
    EXPECT_EQ(format_for_path("-"), PointFormat::Detect);
    EXPECT_EQ(format_for_path("off"), PointFormat::Detect);

    // By content: each format as it would come from standard input.
    EXPECT_EQ(parse_points("OFF\n1 0 0\n1 2 3\n", "<stdin>").points.size(), 1u);
    EXPECT_EQ(parse_points("COFF\n1 0 0\n1 2 3 1 1 1\n", "<stdin>").points.size(), 1u);
    EXPECT_EQ(parse_points("v 1 2 3\n", "<stdin>").points.size(), 1u);
    std::string ply = ply_float_header(1);
    for (float v : {1.f, 2.f, 3.f}) put(ply, v);
    EXPECT_EQ(parse_points(ply, "<stdin>").points, (std::vector<Vec3>{{1, 2, 3}}));
    // ... and the old formats as before.
    EXPECT_EQ(parse_points("3 rbox 1 D3\n1\n1 2 3\n", "<stdin>").points.size(), 1u);
    EXPECT_EQ(parse_points("1 2 3\n", "<stdin>").dimension, 3);
    EXPECT_READ_ERROR("plyx\n1 2 3\n", "t.txt:1:", "'plyx' is not a number");  // not PLY: a bad point line
    EXPECT_READ_ERROR("vx 1 2 3\n", "t.txt:1:", "'vx' is not a number");

    // read_points: the extension wins over the content; other names go by content.
    auto dir = temp_dir();
    std::ofstream(dir / "cube.OFF") << "OFF\n1 0 0\n1 2 3\n";
    std::ofstream(dir / "cube.dat", std::ios::binary) << ply;
    std::ofstream(dir / "xyz.ply") << "1 2 3\n";
    EXPECT_EQ(read_points((dir / "cube.OFF").string()).points.size(), 1u);
    EXPECT_EQ(read_points((dir / "cube.dat").string()).points, (std::vector<Vec3>{{1, 2, 3}}));
    try {
        read_points((dir / "xyz.ply").string());
        FAIL() << "no error";
    } catch (const ReadError& e) {
        EXPECT_NE(std::string(e.what()).find("xyz.ply:1: expected 'ply'"), std::string::npos) << e.what();
    }
    std::filesystem::remove_all(dir);
}

TEST(ReadFormats, CommittedFiles) {
    PointSet off = read_points(HULLSCOPE_TEST_DATA_DIR "/cube.off");
    PointSet obj = read_points(HULLSCOPE_TEST_DATA_DIR "/cube.obj");
    PointSet ply = read_points(HULLSCOPE_TEST_DATA_DIR "/cube_ascii.ply");
    EXPECT_EQ(off.points, kCube);
    ASSERT_EQ(obj.points.size(), 9u);
    EXPECT_EQ(std::vector<Vec3>(obj.points.begin(), obj.points.begin() + 8), kCube);
    EXPECT_EQ(obj.points[8], (Vec3{0.25, 0.5, -0.125}));
    EXPECT_EQ(ply.points, kCube);
    for (const PointSet* s : {&off, &obj, &ply}) {
        Hull hull = QuickHull3D().build(s->points);
        ASSERT_EQ(hull.status, HullStatus::Ok) << s->source;
        EXPECT_EQ(hull.vertices.size(), 8u) << s->source;
        EXPECT_EQ(hull.faces.size(), 6u) << s->source;
    }
}

// n points that need all 17 digits, written in every format.
struct EveryFormat {
    std::vector<Vec3> points;
    std::string qhull, off, obj, ascii_ply, binary_ply;
};

EveryFormat every_format(int n) {
    EveryFormat f;
    for (int i = 0; i < n; ++i) f.points.push_back({i * 0.1, -i / 3.0, 1e-5 * i * i});
    const std::string count = std::to_string(f.points.size());
    const std::string properties = "\nproperty double x\nproperty double y\nproperty double z\nend_header\n";
    f.qhull = "3 big\n" + count + "\n";
    f.off = "OFF\n" + count + " 0 0\n";
    f.ascii_ply = "ply\nformat ascii 1.0\nelement vertex " + count + properties;
    f.binary_ply = "ply\nformat binary_little_endian 1.0\nelement vertex " + count + properties;
    char buf[128];
    for (Vec3 p : f.points) {
        std::snprintf(buf, sizeof buf, "%.17g %.17g %.17g\n", p.x, p.y, p.z);
        f.qhull += buf;
        f.off += buf;
        f.ascii_ply += buf;
        f.obj += std::string("v ") + buf;
        put(f.binary_ply, p.x);
        put(f.binary_ply, p.y);
        put(f.binary_ply, p.z);
    }
    return f;
}

TEST(ReadFormats, ManyPointsRoundTripInEveryFormat) {
    const EveryFormat f = every_format(20000);
    const std::vector<Vec3>& expected = f.points;
    const std::string &off = f.off, &obj = f.obj, &ascii = f.ascii_ply, &binary = f.binary_ply;
    for (const std::string* text : {&off, &obj, &ascii, &binary}) {
        PointSet s = parse_points(*text, "big");
        ASSERT_EQ(s.points.size(), expected.size());
        for (std::size_t i = 0; i < expected.size(); ++i) ASSERT_EQ(s.points[i], expected[i]) << i;
    }
}

// read_points reads a file a piece at a time (a megabyte), and a pipe without knowing its size:
// every format gives the same points from memory, a regular file and a pipe, with lines and
// binary records that straddle the pieces.
namespace piped {

// Reads `bytes` with read_points through a named pipe, written by another thread, so that the
// reader cannot know the size beforehand; the ReadError's message instead, when it throws.
std::variant<PointSet, std::string> read_through_pipe(const std::string& bytes, const std::filesystem::path& dir) {
    const std::filesystem::path fifo = dir / "pipe";
    std::filesystem::remove(fifo);
    EXPECT_EQ(mkfifo(fifo.c_str(), 0600), 0) << std::strerror(errno);
    std::thread writer([&] {
        std::ofstream out(fifo, std::ios::binary);
        out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    });
    std::variant<PointSet, std::string> result;
    try {
        result = read_points(fifo.string());
    } catch (const ReadError& e) {
        result = std::string(e.what());
    }
    writer.join();  // the failures here are found at the end of the input: the writer finishes
    return result;
}

}  // namespace piped

TEST(ReadFormats, FilesAndPipesGiveWhatMemoryGives) {
    const std::filesystem::path dir = temp_dir();
    const EveryFormat f = every_format(60000);
    const std::vector<Vec3>& expected = f.points;
    const std::string &text = f.qhull, &ply = f.binary_ply;
    ASSERT_GT(text.size(), std::size_t(2) << 20);  // more than two pieces
    for (const std::string* bytes : {&text, &ply}) {
        std::ofstream(dir / "points.dat", std::ios::binary) << *bytes;
        EXPECT_EQ(read_points((dir / "points.dat").string()).points, expected);
        auto piped = piped::read_through_pipe(*bytes, dir);
        ASSERT_TRUE(std::holds_alternative<PointSet>(piped)) << std::get<std::string>(piped);
        EXPECT_EQ(std::get<PointSet>(piped).points, expected);
    }
    // A binary body cut short says the same where its size was not known beforehand.
    std::string cut = ply_float_header(1000) + std::string(1000 * 12 - 400, '\0');
    const std::string reason = "binary body ends at byte " + std::to_string(cut.size()) + ", 400 bytes short of 1000 vertices";
    EXPECT_NE(format_error(cut, PointFormat::Detect).find(reason), std::string::npos);
    auto piped = piped::read_through_pipe(cut, dir);
    ASSERT_TRUE(std::holds_alternative<std::string>(piped));
    EXPECT_NE(std::get<std::string>(piped).find(reason), std::string::npos) << std::get<std::string>(piped);
    // A header count far beyond the data allocates nothing for it, in a pipe too.
    piped = piped::read_through_pipe(ply_float_header(1000000000) + std::string(12, '\0'), dir);
    ASSERT_TRUE(std::holds_alternative<std::string>(piped));
    EXPECT_NE(std::get<std::string>(piped).find("11999999988 bytes short of 1000000000 vertices"), std::string::npos)
        << std::get<std::string>(piped);
    std::filesystem::remove_all(dir);
}

// ---- writers ----------------------------------------------------------------------------------

TEST(WriteHull, OffParsesBackCcw) {
    Hull hull = cube_hull();
    std::ostringstream out;
    write_off(out, hull);
    std::string text = out.str();
    EXPECT_EQ(text.rfind("OFF\n8 6 0\n", 0), 0u) << text;
    Off off = parse_off(text);
    ASSERT_EQ(off.vertices.size(), 8u);
    for (std::size_t i = 0; i < 8; ++i) EXPECT_EQ(off.vertices[i], hull.positions[i]) << i;
    for (std::size_t f = 0; f < 6; ++f) EXPECT_EQ(off.faces[f], hull.faces[f].vertices);
    expect_ccw(off, hull);
}

TEST(WriteHull, ObjOneBased) {
    Hull hull = cube_hull();
    std::ostringstream out;
    write_obj(out, hull);
    std::istringstream in(out.str());
    std::string line;
    std::getline(in, line);
    EXPECT_EQ(line[0], '#');
    int v = 0, f = 0;
    while (std::getline(in, line)) {
        std::istringstream ls(line);
        std::string tag;
        ls >> tag;
        if (tag == "v") {
            std::string x, y, z;
            ls >> x >> y >> z;
            EXPECT_EQ((Vec3{std::strtod(x.c_str(), nullptr), std::strtod(y.c_str(), nullptr),
                            std::strtod(z.c_str(), nullptr)}),
                      hull.positions[v]);
            ++v;
        } else if (tag == "f") {
            std::vector<int> face;
            for (int i; ls >> i;) face.push_back(i - 1);
            EXPECT_EQ(face, hull.faces[f].vertices);
            ++f;
        } else {
            EXPECT_EQ(tag[0], '#') << line;
        }
    }
    EXPECT_EQ(v, 8);
    EXPECT_EQ(f, 6);
}

TEST(WriteHull, JsonHasEverything) {
    Hull hull = cube_hull();
    json j = json::parse(hull_to_json(hull).dump());
    EXPECT_EQ(j["status"], hull_status_name(HullStatus::Ok));
    EXPECT_EQ(j["dimension"], 3);
    EXPECT_EQ(j["tolerance"].get<double>(), hull.tolerance);
    ASSERT_EQ(j["vertices"].size(), 8u);
    EXPECT_EQ(j["vertices"][3]["index"], 13);
    EXPECT_EQ(j["vertices"][5]["position"][2].get<double>(), hull.positions[5].z);
    ASSERT_EQ(j["faces"].size(), 6u);
    EXPECT_EQ(j["faces"][1]["vertices"].get<std::vector<int>>(), hull.faces[1].vertices);
    EXPECT_EQ(j["faces"][1]["normal"][2].get<double>(), hull.faces[1].plane.normal.z);
    EXPECT_EQ(j["faces"][1]["offset"].get<double>(), hull.faces[1].plane.offset);
    ASSERT_EQ(j["half_edges"].size(), 24u);
    EXPECT_EQ(keys(j["half_edges"][0]), (std::set<std::string>{"vert", "next", "twin", "face"}));
    EXPECT_EQ(j["half_edges"][7]["twin"], hull.edges[7].twin);
    EXPECT_EQ(j["counts"]["vertices"], 8);
    EXPECT_EQ(j["counts"]["faces"], 6);
    EXPECT_EQ(j["counts"]["edges"], 12);
    EXPECT_EQ(j["counts"]["merges"], 2);
    EXPECT_FALSE(j.contains("message"));
}

TEST(WriteHull, JsonOfNoHull) {
    Hull hull;
    hull.status = HullStatus::Invalid;
    hull.message = "point 3 has a coordinate that is not finite (NaN or infinity)";
    json j = hull_to_json(hull);
    EXPECT_EQ(j["status"], hull_status_name(HullStatus::Invalid));
    EXPECT_EQ(j["message"], hull.message);
    EXPECT_TRUE(j["faces"].empty());
    std::ostringstream off;
    write_off(off, hull);
    EXPECT_EQ(off.str(), "OFF\n0 0 0\n");
}

TEST(WriteHull, FileByExtension) {
    Hull hull = cube_hull();
    auto dir = temp_dir();
    write_hull_file((dir / "h.off").string(), hull);
    write_hull_file((dir / "h.OBJ").string(), hull);
    write_hull_file((dir / "h.json").string(), hull);
    EXPECT_EQ(parse_off(slurp(dir / "h.off")).faces.size(), 6u);
    EXPECT_NE(slurp(dir / "h.OBJ").find("\nf "), std::string::npos);
    EXPECT_EQ(json::parse(slurp(dir / "h.json"))["counts"]["faces"], 6);
    EXPECT_TRUE(hull_file_extension_known("a/b.Off"));
    EXPECT_FALSE(hull_file_extension_known("a.d/b"));

    try {
        write_hull_file((dir / "h.stl").string(), hull);
        FAIL() << "no error";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("h.stl"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("'.stl'"), std::string::npos) << e.what();
    }
    EXPECT_FALSE(std::filesystem::exists(dir / "h.stl"));
    EXPECT_THROW(write_hull_file((dir / "no" / "such" / "h.off").string(), hull), std::runtime_error);
    std::filesystem::remove_all(dir);
}

// ---- OutputFile: whole files or none ----------------------------------------------------------

std::string write_error_of(const std::function<void()>& f) {
    try {
        f();
    } catch (const WriteError& e) {
        return e.what();
    }
    return "";
}

std::vector<std::string> names_in(const std::filesystem::path& dir) {
    std::vector<std::string> names;
    for (const auto& entry : std::filesystem::directory_iterator(dir)) names.push_back(entry.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
}

TEST(OutputFile, NothingUnderTheNameUntilCommitted) {
    auto dir = temp_dir();
    const auto path = dir / "out.txt";
    {
        OutputFile file(path.string());
        file.write("hello ");
        file.out() << "world" << '\n';
        EXPECT_FALSE(std::filesystem::exists(path));  // only the temporary, beside it
        EXPECT_EQ(names_in(dir).size(), 1u);
        file.commit();
    }
    EXPECT_EQ(slurp(path), "hello world\n");
    EXPECT_EQ(names_in(dir), std::vector<std::string>{"out.txt"});
    std::filesystem::remove_all(dir);
}

TEST(OutputFile, AbandonedWriteLeavesTheEarlierFile) {
    auto dir = temp_dir();
    const auto path = dir / "out.txt";
    std::ofstream(path) << "earlier";
    {
        OutputFile file(path.string());
        file.write("half of a new");
    }  // destroyed without commit: an exception or an early return
    EXPECT_EQ(slurp(path), "earlier");
    EXPECT_EQ(names_in(dir), std::vector<std::string>{"out.txt"});
    std::filesystem::remove_all(dir);
}

TEST(OutputFile, RefusedTargetsSayTheSystemsReason) {
    auto dir = temp_dir();
    std::filesystem::create_directory(dir / "folder.off");
    std::ofstream(dir / "plain") << "x";
    auto open = [](const std::filesystem::path& p) { return [p] { OutputFile f(p.string()); }; };
    EXPECT_EQ(write_error_of(open(dir / "folder.off")), "cannot write '" + (dir / "folder.off").string() + "': Is a directory");
    EXPECT_NE(write_error_of(open(dir / "plain" / "x.off")).find("Not a directory"), std::string::npos);
    EXPECT_NE(write_error_of(open(dir / "missing" / "x.off")).find("No such file or directory"), std::string::npos);
    EXPECT_EQ(write_error_of(open("")), "cannot write a file with an empty name");
    EXPECT_EQ(names_in(dir), (std::vector<std::string>{"folder.off", "plain"}));
    std::filesystem::remove_all(dir);
}

TEST(OutputFile, ADeviceIsWrittenInPlaceAndItsErrorsReported) {
    if (access("/dev/full", W_OK) != 0) GTEST_SKIP() << "no writable /dev/full";
    const std::string error = write_error_of([] {
        OutputFile file("/dev/full");
        file.write(std::string(1 << 16, 'x'));
        file.commit();
    });
    EXPECT_EQ(error, "cannot write '/dev/full': No space left on device");
}

TEST(OutputFile, ALinkKeepsPointingAtTheFileItNames) {
    auto dir = temp_dir();
    std::ofstream(dir / "real.txt") << "old";
    std::filesystem::create_symlink("real.txt", dir / "link.txt");
    OutputFile file((dir / "link.txt").string());
    file.write("new");
    file.commit();
    EXPECT_TRUE(std::filesystem::is_symlink(dir / "link.txt"));
    EXPECT_EQ(slurp(dir / "real.txt"), "new");
    std::filesystem::remove_all(dir);
}

TEST(WriteHull, AFailedWriteLeavesNoPartialFile) {
    if (access("/dev/full", W_OK) != 0) GTEST_SKIP() << "no writable /dev/full";
    auto dir = temp_dir();
    std::filesystem::create_symlink("/dev/full", dir / "full.off");
    const std::string error = write_error_of([&] { write_hull_file((dir / "full.off").string(), cube_hull()); });
    EXPECT_NE(error.find("No space left on device"), std::string::npos) << error;
    EXPECT_EQ(names_in(dir), std::vector<std::string>{"full.off"});
    std::filesystem::remove_all(dir);
}

TEST(WriteHull, BuiltHullIsCcw) {
    PointSet set = read_points(HULLSCOPE_TEST_DATA_DIR "/cube8.xyz");
    QuickHull3D qh;
    Hull hull = qh.build(set.points);
    ASSERT_EQ(hull.status, HullStatus::Ok) << hull.message;
    std::ostringstream out;
    write_off(out, hull);
    Off off = parse_off(out.str());
    EXPECT_EQ(off.vertices.size(), 8u);
    EXPECT_EQ(off.faces.size(), 6u);
    expect_ccw(off, hull);
    json j = hull_to_json(hull);
    EXPECT_EQ(j["vertices"].size(), 8u);
    EXPECT_EQ(j["half_edges"].size(), 24u);
}

// ---- event JSON -----------------------------------------------------------------------------

TEST(EventJson, EveryTypeHasItsFields) {
    const std::map<std::string, std::set<std::string>> expected = {
        {"stage", {"kind", "number", "label"}},
        {"dimension", {"dimension", "input_dimension", "fallback", "tolerance", "dropped_axis", "normal"}},
        {"done", {"iterations", "vertices", "faces", "edges", "merges", "inverted_repairs", "tolerance"}},
        {"faces_created", {"faces", "sizes", "vertices", "planes"}},
        {"faces_changed", {"faces", "sizes", "vertices", "planes"}},
        {"faces_deleted", {"faces", "into"}},
        {"points_moved", {"status", "points", "faces"}},
        {"points_added", {"points", "positions"}},
        {"points_removed", {"points"}},
        {"simplex_search", {"points", "pair_distance", "line_distance", "plane_distance", "tolerance"}},
        {"extreme_point", {"face", "point", "distance"}},
        {"visible_faces", {"faces", "distances"}},
        {"horizon", {"edges"}},
        {"merge", {"face", "absorbed", "also_absorbed", "reason", "rule", "distance", "limit"}},
        {"inverted_face", {"face", "reference", "reference_distance", "area", "neighbor"}},
    };
    std::set<std::string> seen;
    for (std::size_t i = 0; i < kEventTypeCount; ++i)
        with_event_type(i, [&](const auto& blank) {
            const Event e = blank;
            json j = event_to_json(e);
            std::string type = j["type"];
            EXPECT_EQ(type, event_type_name(e));
            ASSERT_TRUE(expected.count(type)) << type;
            std::set<std::string> want = expected.at(type);
            want.insert("type");
            EXPECT_EQ(keys(j), want) << type;
            seen.insert(type);
        });
    EXPECT_EQ(seen.size(), expected.size());
}

TEST(EventJson, SpansDoublesAndReasons) {
    const int faces[] = {0, 1};
    const int sizes[] = {3, 4};
    const int polygons[] = {4, 9, 2, 4, 2, 7, 8};
    const Plane planes[] = {{{0, 0, 1}, 0.1 + 0.2}, {{1, 0, 0}, -3.3306690738754696e-16}};
    FacesCreatedEvent made;
    made.faces = faces, made.sizes = sizes, made.vertices = polygons, made.planes = planes;
    json j = json::parse(event_to_json(made).dump());
    EXPECT_EQ(j["type"], "faces_created");
    EXPECT_EQ(j["sizes"], json({3, 4}));
    EXPECT_EQ(j["vertices"].size(), 7u);
    EXPECT_EQ(j["planes"][0][3].get<double>(), 0.1 + 0.2);  // 0.30000000000000004: must survive the text
    EXPECT_EQ(j["planes"][1][3].get<double>(), -3.3306690738754696e-16);
    EXPECT_EQ(event_to_json(made, 2)["type"], "edges_created");  // a 2-D run's words

    const HorizonEdge edges[] = {{1, 2, 10, 11, -2.5e-16}, {2, 3, 12, 13}};
    HorizonEvent horizon;
    horizon.edges = edges;
    j = event_to_json(horizon);
    EXPECT_EQ(j["edges"][0]["outside_distance"].get<double>(), -2.5e-16);
    // Not recorded (a trace of format 1): null.
    EXPECT_EQ(j["edges"][1],
              json({{"tail", 2}, {"head", 3}, {"inside", 12}, {"outside", 13}, {"outside_distance", nullptr}}));

    const int also[] = {12};
    MergeEvent merge;
    merge.face = 6;
    merge.absorbed = 7;
    merge.reason = MergeReason::Concave;
    merge.rule = MergeRule::Corner;
    merge.distance = -1e-17;
    merge.also_absorbed = also;
    j = event_to_json(merge);
    EXPECT_EQ(j["reason"], "concave");
    EXPECT_EQ(j["rule"], "corner");
    EXPECT_EQ(j["also_absorbed"], json({12}));
    EXPECT_EQ(j["distance"].get<double>(), -1e-17);
    merge.reason = MergeReason::Inverted;
    EXPECT_EQ(event_to_json(merge)["reason"], "inverted");

    const double distances[] = {0.5, 1.0 / 3.0};
    const int visible[] = {3, 9};
    VisibleFacesEvent vis;
    vis.faces = visible;
    vis.distances = distances;
    j = json::parse(event_to_json(vis).dump());
    EXPECT_EQ(j["distances"][1].get<double>(), 1.0 / 3.0);

    PointsMovedEvent moved;  // empty spans are empty arrays, not null
    j = event_to_json(moved);
    EXPECT_EQ(j["status"], "interior");
    EXPECT_TRUE(j["points"].is_array());
    EXPECT_TRUE(j["points"].empty());
}

TEST(EventJson, RealRunRoundTrips) {
    PointSet set = read_points(HULLSCOPE_TEST_DATA_DIR "/cube8.xyz");
    EventLog log;
    QuickHull3D qh;
    ASSERT_EQ(qh.build(set.points, {}, &log).status, HullStatus::Ok);
    ASSERT_GT(log.size(), 2u);
    for (const Event& e : log.events()) {
        json j = event_to_json(e);
        EXPECT_EQ(j["type"], event_type_name(e));
        EXPECT_EQ(json::parse(j.dump()), j);  // nothing lost in the text, doubles included
    }
    EXPECT_EQ(event_to_json(log.events().front())["type"], "stage");  // every run's first event
    EXPECT_EQ(event_to_json(log.events().front())["kind"], "setup");
    EXPECT_EQ(event_to_json(log.events()[2])["type"], "dimension");
    EXPECT_EQ(event_to_json(log.events().back())["type"], "done");
}
