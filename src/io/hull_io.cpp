#include "hullscope/hull_io.hpp"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <ostream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "hullscope/compact_hull_io.hpp"
#include "hullscope/output_file.hpp"

namespace hullscope {

namespace {

// %.17g: every double written reads back as the same double.
void put_coords(std::ostream& out, const char* prefix, Vec3 p) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "%s%.17g %.17g %.17g\n", prefix, p.x, p.y, p.z);
    out << buf;
}

nlohmann::json vec_json(Vec3 v) { return nlohmann::json::array({v.x, v.y, v.z}); }

std::string lowercase_extension(const std::string& path) {
    std::size_t slash = path.find_last_of('/');
    std::size_t dot = path.find_last_of('.');
    if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
    std::string ext = path.substr(dot);
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return ext;
}

}  // namespace

void write_off(std::ostream& out, const Hull& hull) {
    out << "OFF\n" << hull.positions.size() << ' ' << hull.faces.size() << " 0\n";
    for (const Vec3& p : hull.positions) put_coords(out, "", p);
    for (const HullFace& face : hull.faces) {
        out << face.vertices.size();
        for (int v : face.vertices) out << ' ' << v;
        out << '\n';
    }
}

void write_obj(std::ostream& out, const Hull& hull) {
    out << "# hullscope convex hull: " << hull.positions.size() << " vertices, "
        << hull.faces.size() << " faces, counter-clockwise seen from outside\n";
    for (const Vec3& p : hull.positions) put_coords(out, "v ", p);
    for (const HullFace& face : hull.faces) {
        out << 'f';
        for (int v : face.vertices) out << ' ' << v + 1;
        out << '\n';
    }
}

nlohmann::json hull_to_json(const Hull& hull) {
    using nlohmann::json;
    json vertices = json::array();
    for (std::size_t i = 0; i < hull.vertices.size(); ++i) {
        Vec3 p = i < hull.positions.size() ? hull.positions[i] : Vec3{};
        vertices.push_back({{"index", hull.vertices[i]}, {"position", vec_json(p)}});
    }
    json faces = json::array();
    for (const HullFace& face : hull.faces)
        faces.push_back({{"vertices", face.vertices},
                         {"normal", vec_json(face.plane.normal)},
                         {"offset", face.plane.offset}});
    json edges = json::array();
    for (const HullEdge& e : hull.edges)
        edges.push_back({{"vert", e.vert}, {"next", e.next}, {"twin", e.twin}, {"face", e.face}});

    json out = {
        {"status", hull_status_name(hull.status)},
        {"dimension", hull.dimension},
        {"fallback", enum_name(hull.fallback)},
        {"extents", {hull.extents[0], hull.extents[1], hull.extents[2]}},
        {"tolerance", hull.tolerance},
        {"vertices", std::move(vertices)},
        {"faces", std::move(faces)},
        {"half_edges", std::move(edges)},
        {"counts", {{"vertices", hull.vertices.size()},
                    {"faces", hull.faces.size()},
                    {"edges", hull.edge_count()},
                    {"iterations", hull.iterations},
                    {"merges", hull.merges},
                    {"inverted_repairs", hull.inverted_repairs}}},
    };
    if (!hull.message.empty()) out["message"] = hull.message;
    return out;
}

bool hull_file_extension_known(const std::string& path) {
    std::string ext = lowercase_extension(path);
    return ext == ".off" || ext == ".obj" || ext == ".json" || ext == ".hull";
}

void write_hull_file(const std::string& path, const Hull& hull) {
    std::string ext = lowercase_extension(path);
    if (!hull_file_extension_known(path))
        throw std::runtime_error("cannot write '" + path + "': unknown extension" +
                                 (ext.empty() ? std::string() : " '" + ext + "'") +
                                 " (use .off, .obj, .json or .hull)");
    if (ext == ".hull") {
        write_compact_hull(path, make_compact_hull(hull));  // std::invalid_argument: no faces
        return;
    }
    OutputFile file(path);
    std::ostream& out = file.out();
    if (ext == ".off")
        write_off(out, hull);
    else if (ext == ".obj")
        write_obj(out, hull);
    else
        out << hull_to_json(hull).dump(1) << '\n';
    file.commit();
}

}  // namespace hullscope
