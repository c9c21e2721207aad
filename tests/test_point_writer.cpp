// Point files as `reduce` writes them: every format reads back, through the readers, as exactly
// the points written, with or without ids.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <iterator>
#include <string>
#include <vector>

#include "hullscope/generators.hpp"
#include "hullscope/point_io.hpp"
#include "hullscope/point_writer.hpp"

namespace hullscope {
namespace {

std::vector<Vec3> awkward_points() {
    std::vector<Vec3> pts = gen::uniform_ball(50, 11);
    pts.push_back({0.1, -0.0, 1e17});
    pts.push_back({5e-324, -1.7976931348623157e308, 142989288169016992.0});
    pts.push_back({1.0 / 3.0, 2.0 / 3.0, -123456.789});
    return pts;
}

void expect_same(const std::vector<Vec3>& got, const std::vector<Vec3>& want) {
    ASSERT_EQ(got.size(), want.size());
    for (std::size_t i = 0; i < want.size(); ++i) {
        EXPECT_EQ(got[i].x, want[i].x) << "point " << i;
        EXPECT_EQ(got[i].y, want[i].y) << "point " << i;
        EXPECT_EQ(got[i].z, want[i].z) << "point " << i;
    }
}

TEST(PointWriter, EveryFormatReadsBackExactly) {
    const std::vector<Vec3> pts = awkward_points();
    std::vector<std::size_t> ids;
    for (std::size_t i = 0; i < pts.size(); ++i) ids.push_back(1000 + 7 * i);
    for (PointWriteFormat f : {PointWriteFormat::Qhull, PointWriteFormat::Off, PointWriteFormat::Obj,
                               PointWriteFormat::Ply}) {
        for (bool with_ids : {false, true}) {
            SCOPED_TRACE(std::string(point_write_format_name(f)) + (with_ids ? " with ids" : ""));
            const std::string bytes = encode_points(pts, 3, f, with_ids ? ids : std::vector<std::size_t>{});
            const PointSet back = parse_points(bytes, "written");  // the format told by content
            EXPECT_EQ(back.dimension, 3);
            expect_same(back.points, pts);
            EXPECT_EQ(bytes.find("# id 1007") != std::string::npos,
                      with_ids && f != PointWriteFormat::Ply);
        }
    }
}

TEST(PointWriter, IdsSitBesideTheirPoints) {
    const std::vector<Vec3> pts = {{1, 2, 3}, {0.5, -0.25, 0}};
    const std::vector<std::size_t> ids = {42, 7};
    EXPECT_EQ(encode_points(pts, 3, PointWriteFormat::Qhull, ids), "3\n2\n1 2 3 # id 42\n0.5 -0.25 0 # id 7\n");
    EXPECT_EQ(encode_points(pts, 3, PointWriteFormat::Off), "OFF\n2 0 0\n1 2 3\n0.5 -0.25 0\n");
    EXPECT_EQ(encode_points(pts, 3, PointWriteFormat::Obj, ids), "v 1 2 3 # id 42\nv 0.5 -0.25 0 # id 7\n");
    EXPECT_EQ(encode_points(pts, 3, PointWriteFormat::Ply, ids),
              "ply\nformat ascii 1.0\nelement vertex 2\nproperty double x\nproperty double y\n"
              "property double z\nproperty uint id\nend_header\n1 2 3 42\n0.5 -0.25 0 7\n");
}

TEST(PointWriter, TwoDimensionalPointsStayTwoDimensional) {
    const std::vector<Vec3> pts = {{1, 2, 0}, {3.25, -4, 0}, {0, 1e-300, 0}};
    const std::string bytes = encode_points(pts, 2, PointWriteFormat::Qhull);
    EXPECT_EQ(bytes, "2\n3\n1 2\n3.25 -4\n0 1e-300\n");
    const PointSet back = parse_points(bytes, "written");
    EXPECT_EQ(back.dimension, 2);
    expect_same(back.points, pts);
    EXPECT_TRUE(point_write_format_holds(PointWriteFormat::Qhull, 2));
    EXPECT_FALSE(point_write_format_holds(PointWriteFormat::Off, 2));
}

TEST(PointWriter, FormatsByNameAndExtension) {
    EXPECT_EQ(point_write_format_for_path("a/b.OFF"), PointWriteFormat::Off);
    EXPECT_EQ(point_write_format_for_path("x.ply"), PointWriteFormat::Ply);
    EXPECT_EQ(point_write_format_for_path("x.obj"), PointWriteFormat::Obj);
    EXPECT_FALSE(point_write_format_for_path("x.txt"));
    EXPECT_FALSE(point_write_format_for_path("-"));
    EXPECT_EQ(point_write_format_named("qhull"), PointWriteFormat::Qhull);
    EXPECT_FALSE(point_write_format_named("xyz"));
}

TEST(PointWriter, ScratchFilesAreWrittenWholeToo) {
    const std::filesystem::path dir = std::filesystem::temp_directory_path() / "hullscope-test-point-writer";
    std::filesystem::create_directories(dir);
    const std::string path = (dir / "candidate.txt").string();
    const std::vector<Vec3> pts = awkward_points();
    for (Durability d : {Durability::Synced, Durability::Scratch}) {
        write_points(path, pts, 3, PointWriteFormat::Qhull, {}, d);
        expect_same(read_points(path).points, pts);
        EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir), std::filesystem::directory_iterator{}), 1)
            << "a temporary was left beside the file";
    }
    std::filesystem::remove_all(dir);
}

TEST(PointWriter, ShortestDecimalRoundTrips) {
    EXPECT_EQ(shortest_decimal(0.1), "0.1");
    EXPECT_EQ(shortest_decimal(1e17), "1e+17");
    EXPECT_EQ(shortest_decimal(-3), "-3");
    for (const Vec3& p : awkward_points())
        for (double v : {p.x, p.y, p.z}) {
            double back = 0;
            ASSERT_EQ(std::sscanf(shortest_decimal(v).c_str(), "%lf", &back), 1);
            EXPECT_EQ(back, v) << shortest_decimal(v);
        }
}

}  // namespace
}  // namespace hullscope
