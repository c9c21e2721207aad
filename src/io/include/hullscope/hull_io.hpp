// Writing hulls: OFF, OBJ, JSON and the compact .hull (compact_hull_io.hpp).
#pragma once

#include <iosfwd>
#include <string>

#include <nlohmann/json_fwd.hpp>

#include "hullscope/quickhull.hpp"

namespace hullscope {

void write_off(std::ostream& out, const Hull& hull);   // hull vertices only, faces CCW outward
void write_obj(std::ostream& out, const Hull& hull);   // 1-based, one "f" per polygon
// {"status", "dimension", "tolerance", "vertices": [{"index": input index, "position"}],
//  "faces": [{"vertices": indices into "vertices", "normal", "offset"}],
//  "half_edges": [{"vert", "next", "twin", "face"}], "counts": {...}, "message" when not ok}
nlohmann::json hull_to_json(const Hull& hull);

// Writes by extension (.off, .obj, .json, .hull), whole or not at all (OutputFile); throws
// std::runtime_error for an unknown extension or a .hull of a hull without faces, WriteError when the file cannot be written.
void write_hull_file(const std::string& path, const Hull& hull);
// Whether write_hull_file knows the path's extension (case-insensitive), to refuse early.
bool hull_file_extension_known(const std::string& path);

}  // namespace hullscope
