#include "hullscope/point_writer.hpp"

#include <charconv>

#include "hullscope/point_io.hpp"

namespace hullscope {

const char* point_write_format_name(PointWriteFormat format) {
    switch (format) {
        case PointWriteFormat::Qhull: return "qhull";
        case PointWriteFormat::Off: return "off";
        case PointWriteFormat::Obj: return "obj";
        case PointWriteFormat::Ply: return "ply";
    }
    return "qhull";
}

std::optional<PointWriteFormat> point_write_format_named(std::string_view name) {
    for (PointWriteFormat f : {PointWriteFormat::Qhull, PointWriteFormat::Off, PointWriteFormat::Obj,
                               PointWriteFormat::Ply})
        if (name == point_write_format_name(f)) return f;
    return std::nullopt;
}

std::optional<PointWriteFormat> point_write_format_for_path(const std::string& path) {
    switch (format_for_path(path)) {
        case PointFormat::Off: return PointWriteFormat::Off;
        case PointFormat::Obj: return PointWriteFormat::Obj;
        case PointFormat::Ply: return PointWriteFormat::Ply;
        default: return std::nullopt;
    }
}

bool point_write_format_holds(PointWriteFormat format, int dimension) {
    return dimension == 3 || format == PointWriteFormat::Qhull;
}

std::string shortest_decimal(double v) {
    char buf[32];
    const auto r = std::to_chars(buf, buf + sizeof buf, v);
    return std::string(buf, r.ptr);
}

std::string encode_points(std::span<const Vec3> points, int dimension, PointWriteFormat format,
                          std::span<const std::size_t> ids) {
    const bool with_ids = !ids.empty();
    const std::string count = std::to_string(points.size());
    std::string out;
    out.reserve(points.size() * (with_ids ? 72 : 60) + 160);
    switch (format) {
        case PointWriteFormat::Qhull: out += std::to_string(dimension) + '\n' + count + '\n'; break;
        case PointWriteFormat::Off: out += "OFF\n" + count + " 0 0\n"; break;
        case PointWriteFormat::Obj: break;
        case PointWriteFormat::Ply:
            out += "ply\nformat ascii 1.0\nelement vertex " + count +
                   "\nproperty double x\nproperty double y\nproperty double z\n";
            if (with_ids) out += "property uint id\n";
            out += "end_header\n";
            break;
    }
    for (std::size_t i = 0; i < points.size(); ++i) {
        const Vec3 p = points[i];
        if (format == PointWriteFormat::Obj) out += "v ";
        out += shortest_decimal(p.x) + ' ' + shortest_decimal(p.y);
        if (dimension == 3) out += ' ' + shortest_decimal(p.z);
        if (with_ids)
            out += (format == PointWriteFormat::Ply ? " " : " # id ") + std::to_string(ids[i]);
        out += '\n';
    }
    return out;
}

void write_points(const std::string& path, std::span<const Vec3> points, int dimension,
                  PointWriteFormat format, std::span<const std::size_t> ids, Durability durability) {
    OutputFile file(path, durability);
    file.write(encode_points(points, dimension, format, ids));
    file.commit();
}

}  // namespace hullscope
