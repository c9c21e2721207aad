// The hull `query` and `validate` work on, from whatever the user has: a .hull file (compact),
// an OFF or OBJ file with faces (a hull made by any code, taken as it is), or points (any point
// file, a trace or a stream: built now, with --eps and --max-vertices).
#pragma once

#include <cctype>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <optional>
#include <stdexcept>
#include <string>

#include "hullscope/compact_hull.hpp"
#include "hullscope/compact_hull_io.hpp"
#include "hullscope/hull_properties.hpp"
#include "hullscope/polygon_mesh_io.hpp"
#include "hullscope/quickhull.hpp"
#include "hullscope/trace_io.hpp"

#include "build_input.hpp"

namespace hullscope::cli {

struct HullSource {
    Hull hull;
    std::optional<CompactHull> compact;  // when read from a .hull file
    std::string kind;                    // "compact", "polygons" or "built"
};

inline bool has_extension(const std::string& path, const char* ext) {
    const std::size_t n = std::char_traits<char>::length(ext);
    if (path.size() < n) return false;
    for (std::size_t i = 0; i < n; ++i)
        if (std::tolower(static_cast<unsigned char>(path[path.size() - n + i])) != ext[i]) return false;
    return true;
}

// The compact hull in the file at `path` when it starts with the .hull magic, else nothing.
// Throws ReadError for a .hull file that cannot be read whole.
inline std::optional<CompactHull> read_if_compact_hull(const std::string& path) {
    std::ifstream head(path, std::ios::binary);
    char magic[8] = {};
    head.read(magic, sizeof magic);
    if (!is_compact_hull(std::string_view(magic, static_cast<std::size_t>(head.gcount())))) return std::nullopt;
    return read_compact_hull(path);
}

// The points have no hull with faces (exit 4): the builder's sentence.
class NoHullError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// Throws ReadError (exit 3) for a file that cannot be read, NoHullError when points give no
// hull with faces.
inline HullSource load_hull_source(const std::string& path, const BuildSettings& settings) {
    HullSource s;
    std::optional<RunInput> input;
    std::error_code ec;
    if (path == "-" || (std::filesystem::exists(path, ec) && !std::filesystem::is_regular_file(path, ec) &&
                        !std::filesystem::is_directory(path, ec))) {
        // Standard input or a pipe can be read once: its bytes, then whichever reader they need.
        std::string data;
        if (path == "-") {
            data.assign(std::istreambuf_iterator<char>(std::cin), std::istreambuf_iterator<char>{});
        } else {
            std::ifstream file(path, std::ios::binary);
            data.assign(std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>{});
        }
        const std::string source = path == "-" ? "<stdin>" : path;
        if (is_compact_hull(data)) {
            s.compact = decode_compact_hull(data, source);
            s.hull = to_hull(*s.compact);
            s.kind = "compact";
            return s;
        }
        input = parse_run_input(data, source);
    } else {
        if ((s.compact = read_if_compact_hull(path))) {
            s.hull = to_hull(*s.compact);
            s.kind = "compact";
            return s;
        }
        if (has_extension(path, ".off") || has_extension(path, ".obj")) {
            PolygonMesh mesh = read_polygon_mesh(path);
            if (!mesh.faces.empty()) {
                s.hull = hull_from_polygons(std::move(mesh.positions), mesh.faces);
                s.kind = "polygons";
                return s;
            }
        }
        input = read_run_input(path);
    }
    const BuildInput in = build_input(std::move(*input), settings);
    s.hull = QuickHull3D().build(in.points, in.options);
    s.kind = "built";
    if (s.hull.status != HullStatus::Ok)
        throw NoHullError(s.hull.message.empty() ? hull_status_name(s.hull.status) : s.hull.message);
    if (s.hull.faces.empty())
        throw NoHullError("the points' hull has no faces (" + std::to_string(s.hull.vertices.size()) +
                                 " vertices: " + (s.hull.dimension == 1 ? "a segment" : "a point") + ")");
    return s;
}

}  // namespace hullscope::cli
