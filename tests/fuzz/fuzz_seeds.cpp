// Writes the seed corpora of the fuzz targets: fuzz_seeds DATA_DIR OUT_DIR
//   OUT_DIR/point_io/  every file of DATA_DIR (tests/data), plus small generated sets in each
//                      format the readers know (plain, qhull, OFF, OBJ, PLY ascii and binary)
//   OUT_DIR/hull/      small generated sets in each of fuzz_hull's encodings (hull_input.hpp)
//   OUT_DIR/trace/     the traces of DATA_DIR, and the trace of each finite set of hull/
//                      (merges, flat, collinear, duplicates, tiny, huge) written by encode_trace
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "hull_input.hpp"
#include "hullscope/events.hpp"
#include "hullscope/generators.hpp"
#include "hullscope/quickhull.hpp"
#include "hullscope/trace_io.hpp"

namespace fs = std::filesystem;
using hullscope::Vec3;

namespace {

void write(const fs::path& path, const std::string& bytes) {
    std::ofstream out(path, std::ios::binary);
    out << bytes;
    if (!out) {
        std::fprintf(stderr, "fuzz_seeds: cannot write %s\n", path.c_str());
        std::exit(1);
    }
}

std::string num(double v) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    return buf;
}

template <class T>
void put(std::string& s, T v) {
    char b[sizeof(T)];
    std::memcpy(b, &v, sizeof v);
    s.append(b, sizeof v);
}

void reader_seeds(const fs::path& dir, const std::string& name, const std::vector<Vec3>& p) {
    std::string plain, commas, qhull = "3 rbox " + std::to_string(p.size()) + " D3\n" + std::to_string(p.size()) + "\n",
                       off = "OFF\n" + std::to_string(p.size()) + " 1 0\n", obj = "# obj\no x\n",
                       normals, ply = "ply\nformat ascii 1.0\ncomment seed\nelement vertex " + std::to_string(p.size()) +
                                      "\nproperty float x\nproperty float y\nproperty float z\nproperty uchar red\n"
                                      "element face 1\nproperty list uchar int vertex_indices\nend_header\n",
                       bin = "ply\nformat binary_little_endian 1.0\nelement vertex " + std::to_string(p.size()) +
                             "\nproperty double x\nproperty float y\nproperty double z\nproperty short s\n"
                             "element face 1\nproperty list uchar int vertex_indices\nend_header\n";
    for (const Vec3& v : p) {
        std::string xyz = num(v.x) + " " + num(v.y) + " " + num(v.z);
        plain += xyz + "\n";
        commas += num(v.x) + ", " + num(v.y) + "," + num(v.z) + " # c\r\n";
        qhull += xyz + " \n";
        off += xyz + "\n";
        obj += "v " + xyz + "\n";
        normals += xyz + " 0 0 1\n";
        ply += xyz + " 7\n";
        put(bin, v.x);
        put(bin, static_cast<float>(v.y));
        put(bin, v.z);
        put(bin, std::int16_t{-3});
    }
    off += "3 0 1 2\n";
    obj += "f 1 2 3\n";
    ply += "3 0 1 2\n";
    put(bin, std::uint8_t{3});
    for (std::int32_t k : {0, 1, 2}) put(bin, k);
    write(dir / (name + ".xyz"), plain);
    write(dir / (name + ".csv"), commas);
    write(dir / (name + ".qhull"), qhull);
    write(dir / (name + ".off"), off);
    write(dir / (name + ".obj"), obj);
    write(dir / (name + ".pwn"), normals);
    write(dir / (name + ".ply"), ply);
    write(dir / (name + "_binary.ply"), bin);
}

// Encoding 0: raw doubles.
std::string raw(const std::vector<Vec3>& p) {
    std::string s(1, '\0');
    for (const Vec3& v : p) {
        put(s, v.x);
        put(s, v.y);
        put(s, v.z);
    }
    return s;
}

// Encoding 1 (or 2 with a scale and an offset): coordinates k / 8.
std::string bytes8(const std::vector<Vec3>& p, int mode, int a = 128, int b = 0) {
    std::string s(1, static_cast<char>(mode));
    if (mode == 2) s += {static_cast<char>(a), static_cast<char>(b)};
    for (const Vec3& v : p)
        for (double c : {v.x, v.y, v.z}) s += static_cast<char>(static_cast<std::int8_t>(std::lround(c * 8)));
    return s;
}

// Encoding 3: base k / 8 plus offsets b * 2^-eps.
std::string perturbed(const std::vector<Vec3>& p, int scale, int eps, std::uint64_t seed) {
    std::string s = {'\3', static_cast<char>(scale), static_cast<char>(eps)};
    hullscope::gen::Rng rng(seed);
    for (const Vec3& v : p) {
        for (double c : {v.x, v.y, v.z}) s += static_cast<char>(static_cast<std::int8_t>(std::lround(c * 8)));
        for (int k = 0; k < 3; ++k) s += static_cast<char>(static_cast<std::int8_t>(rng.below(256) - 128));
    }
    return s;
}

std::vector<Vec3> scaled(std::vector<Vec3> p, double s) {
    for (Vec3& v : p) v = v * s;
    return p;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 3) {
        std::fprintf(stderr, "usage: fuzz_seeds DATA_DIR OUT_DIR\n");
        return 2;
    }
    fs::path data = argv[1], out = argv[2];
    fs::create_directories(out / "point_io");
    fs::create_directories(out / "hull");
    fs::create_directories(out / "trace");
    namespace gen = hullscope::gen;

    for (const auto& entry : fs::directory_iterator(data))
        if (entry.is_regular_file()) fs::copy_file(entry.path(), out / "point_io" / entry.path().filename(),
                                                   fs::copy_options::overwrite_existing);
    reader_seeds(out / "point_io", "gen_cube", gen::uniform_cube(6, 1));
    reader_seeds(out / "point_io", "gen_tiny", {{1e-320, -0.0, 5e-324}, {1e300, -1e-300, 2.5E+10}});
    write(out / "point_io" / "plain2d.txt", "1 2\n3,4\n# c\n5 6\n");
    write(out / "point_io" / "qhull2d.txt", "2 rbox 3 D2\n3\n0.5 0.25\n-1 2\n3 4\n");
    write(out / "point_io" / "noff.off", "nOFF\n3\n1 0 0\n1 2 3\n");
    write(out / "point_io" / "stcnoff.off", "STCNOFF\n1 0 0\n1 2 3 0 0 1 1 1 1 1 0.5 0.5\n");

    const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
    const std::vector<Vec3> corners = {{-1, -1, -1}, {1, -1, -1}, {-1, 1, -1}, {1, 1, -1},
                                       {-1, -1, 1},  {1, -1, 1},  {-1, 1, 1},  {1, 1, 1}};
    const std::vector<Vec3> octahedron = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}, {0, 0, 0}};
    const std::vector<Vec3> square = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}, {0.5, 0.5, 0}};
    struct Named {
        const char* name;
        std::vector<Vec3> points;
    };
    const std::vector<Named> sets = {
        {"cube", gen::uniform_cube(40, 2)},       {"ball", gen::uniform_ball(40, 3)},
        {"sphere", gen::on_sphere(40, 4)},        {"gaussian", gen::gaussian(30, 5)},
        {"lattice3", gen::lattice(3)},            {"cube_surface", gen::cube_surface(40, 6)},
        {"cylinder", gen::cylinder(3, 6)},        {"disc", gen::uniform_disc(12, 7)},
        {"circle", gen::on_circle(12, 8)},        {"segment", gen::on_segment(10, 9)},
        {"clusters", gen::clusters(60, 10, 1e-13, 6)}, {"shell", gen::spherical_shell(40, 11, 1e-6)},
        {"far", gen::far_ball(30, 12, 1e6)},      {"corners", corners},
        {"octahedron", octahedron},               {"square", square},
        {"tiny", scaled(gen::uniform_cube(20, 13), 1e-60)}, {"huge", scaled(gen::uniform_cube(20, 14), 1e60)},
        {"special", {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {nan, 0, 0}}},
        {"infinite", {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, inf}}},
        {"subnormal", {{0, 0, 0}, {5e-324, 0, 0}, {0, 5e-324, 0}, {0, 0, 5e-324}}},
        {"duplicates", {{1, 2, 3}, {1, 2, 3}, {1, 2, 3}, {1, 2, 3}, {1, 2, 3}, {-1, 2, 3}}},
    };
    for (const Named& s : sets) write(out / "hull" / (std::string("raw_") + s.name), raw(s.points));
    for (const auto& entry : fs::directory_iterator(data))
        if (entry.is_regular_file() && entry.path().extension() == ".trace")
            fs::copy_file(entry.path(), out / "trace" / entry.path().filename(), fs::copy_options::overwrite_existing);
    for (const Named& s : sets) {  // a trace holds finite points only
        const bool finite = std::all_of(s.points.begin(), s.points.end(), [](const Vec3& p) {
            return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
        });
        if (!finite) continue;
        hullscope::EventLog log;
        hullscope::QuickHull3D().build(s.points, {}, &log);
        write(out / "trace" / (std::string(s.name) + ".trace"), hullscope::encode_trace(s.points, 3, {}, log));
    }
    write(out / "hull" / "lattice_corners", bytes8(corners, 1));
    write(out / "hull" / "lattice_octahedron", bytes8(octahedron, 1));
    write(out / "hull" / "lattice_square", bytes8(square, 1));
    write(out / "hull" / "lattice_3", bytes8(gen::lattice(3), 1));
    write(out / "hull" / "lattice_cube", bytes8(scaled(gen::uniform_cube(60, 15), 15), 1));
    write(out / "hull" / "scaled_small", bytes8(gen::lattice(3), 2, 10, 0));
    write(out / "hull" / "scaled_big", bytes8(gen::lattice(3), 2, 240, 0));
    write(out / "hull" / "scaled_far", bytes8(corners, 2, 128, 2 * (64 + 30)));
    write(out / "hull" / "perturbed_corners", perturbed(corners, 128, 40, 16));
    write(out / "hull" / "perturbed_square", perturbed(square, 128, 50, 17));
    write(out / "hull" / "perturbed_lattice", perturbed(gen::lattice(3), 128, 45, 18));
    write(out / "hull" / "perturbed_tiny", perturbed(gen::lattice(2), 20, 30, 19));
    std::printf("fuzz_seeds: wrote %s/point_io, %s/hull and %s/trace\n", out.c_str(), out.c_str(), out.c_str());
    return 0;
}
