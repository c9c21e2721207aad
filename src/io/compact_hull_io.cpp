// .hull files (format in compact_hull_io.hpp).

#include "hullscope/compact_hull_io.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iostream>
#include <iterator>
#include <vector>

#include "hullscope/output_file.hpp"
#include "hullscope/point_io.hpp"
#include "trace_bytes.hpp"

namespace hullscope {

using trace_bytes::In;
using trace_bytes::Out;

namespace {

void put_index(Out& o, std::uint64_t v, int bytes) {
    for (int i = 0; i < bytes; ++i) o.u8(static_cast<std::uint8_t>((v >> (8 * i)) & 0xFF));
}

std::uint32_t get_index(In& in, int bytes, const char* what) {
    std::uint32_t v = 0;
    for (int i = 0; i < bytes; ++i) v |= std::uint32_t(in.u8(what)) << (8 * i);
    return v;
}

Vec3 get_vec(In& in, const char* what) {
    const std::size_t at = in.pos();
    Vec3 v;
    v.x = in.f64(what), v.y = in.f64(what), v.z = in.f64(what);
    if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z)) in.fail(at, std::string(what) + " is not finite");
    return v;
}

template <class Index> CompactHullOf<Index> read_body(In& in, std::uint32_t nv, std::uint32_t nf, std::uint32_t nh,
                                                      double tolerance, Vec3 centroid) {
    constexpr int w = sizeof(Index);
    CompactHullOf<Index> c;
    c.tolerance = tolerance;
    c.centroid = centroid;
    c.vertices.reserve(nv);
    for (std::uint32_t i = 0; i < nv; ++i) c.vertices.push_back(get_vec(in, "a vertex"));
    c.planes.reserve(nf);
    for (std::uint32_t f = 0; f < nf; ++f) {
        const std::size_t at = in.pos();
        Plane p;
        p.normal = get_vec(in, "a plane's normal");
        p.offset = in.f64("a plane's offset");
        if (!std::isfinite(p.offset)) in.fail(at + 24, "a plane's offset is not finite");
        if (std::fabs(length(p.normal) - 1) > 1e-9) in.fail(at, "the normal of face " + std::to_string(f) + " is not of unit length");
        c.planes.push_back(p);
    }
    auto index = [&](std::uint32_t limit, const char* what) {
        const std::size_t at = in.pos();
        const std::uint32_t v = get_index(in, w, what);
        if (v >= limit)
            in.fail(at, std::string(what) + " " + std::to_string(v) + " is out of range (" + std::to_string(limit) + ")");
        return static_cast<Index>(v);
    };
    for (std::uint32_t f = 0; f < nf; ++f) c.face_edge.push_back(index(nh, "a face's first half-edge"));
    const std::size_t edges_at = in.pos();
    for (std::uint32_t e = 0; e < nh; ++e) {
        typename CompactHullOf<Index>::Edge edge;
        edge.vert = index(nv, "a half-edge's vertex");
        edge.next = index(nh, "a half-edge's next");
        edge.twin = index(nh, "a half-edge's twin");
        edge.face = index(nf, "a half-edge's face");
        c.edges.push_back(edge);
    }
    // The topology: twins run back in another face, and each face's loop closes in it, every
    // half-edge in exactly one loop.
    auto edge_at = [&](std::size_t e) { return edges_at + e * 4 * w; };
    for (std::uint32_t e = 0; e < nh; ++e) {
        const auto& x = c.edges[e];
        const auto& t = c.edges[x.twin];
        if (t.twin != e || t.face == x.face || t.vert != c.edges[x.next].vert)
            in.fail(edge_at(e), "half-edge " + std::to_string(e) + "'s twin " + std::to_string(x.twin) +
                                    " does not run back along it in another face");
        if (c.edges[x.next].face != x.face)
            in.fail(edge_at(e), "half-edge " + std::to_string(e) + "'s next is in another face");
    }
    std::vector<char> in_loop(nh, 0);
    for (std::uint32_t f = 0; f < nf; ++f) {
        Index e = c.face_edge[f];
        std::uint32_t steps = 0;
        do {
            if (c.edges[e].face != f || in_loop[e] || ++steps > nh)
                in.fail(edge_at(e), "face " + std::to_string(f) + "'s loop of half-edges does not close in it");
            in_loop[e] = 1;
            e = c.edges[e].next;
        } while (e != c.face_edge[f]);
        if (steps < 3) in.fail(edge_at(e), "face " + std::to_string(f) + " has " + std::to_string(steps) + " vertices");
    }
    for (std::uint32_t e = 0; e < nh; ++e)
        if (!in_loop[e]) in.fail(edge_at(e), "half-edge " + std::to_string(e) + " is in no face's loop");
    return c;
}

}  // namespace

bool is_compact_hull(std::string_view bytes) { return bytes.substr(0, kCompactHullMagic.size()) == kCompactHullMagic; }

std::string encode_compact_hull(const CompactHull& hull) {
    Out o;
    hull.visit([&](const auto& c) {
        const int w = static_cast<int>(c.kIndexBytes);
        o.bytes.append(kCompactHullMagic);
        o.u32(kCompactHullFormatVersion);
        o.u32(static_cast<std::uint32_t>(w));
        o.u32(static_cast<std::uint32_t>(c.vertices.size()));
        o.u32(static_cast<std::uint32_t>(c.planes.size()));
        o.u32(static_cast<std::uint32_t>(c.edges.size()));
        o.f64(c.tolerance);
        for (const Vec3& v : {c.centroid}) o.f64(v.x), o.f64(v.y), o.f64(v.z);
        for (const Vec3& v : c.vertices) o.f64(v.x), o.f64(v.y), o.f64(v.z);
        for (const Plane& p : c.planes) o.f64(p.normal.x), o.f64(p.normal.y), o.f64(p.normal.z), o.f64(p.offset);
        for (auto e : c.face_edge) put_index(o, e, w);
        for (const auto& e : c.edges)
            for (auto i : {e.vert, e.next, e.twin, e.face}) put_index(o, i, w);
    });
    o.u32(trace_bytes::crc32(o.bytes));
    return std::move(o.bytes);
}

CompactHull decode_compact_hull(std::string_view bytes, const std::string& source) {
    In in(bytes, source);
    if (!is_compact_hull(bytes)) in.fail(0, "not a hullscope .hull file (bad magic: expected \"HSHULL\", 0x1A, 0x00)");
    in.need(kCompactHullMagic.size(), "magic");
    for (std::size_t i = 0; i < kCompactHullMagic.size(); ++i) in.u8("magic");
    const std::uint32_t version = in.u32("format version");
    if (version != kCompactHullFormatVersion)
        in.fail(8, "unsupported .hull format version " + std::to_string(version) + " (this hullscope reads version 1)");
    const std::uint32_t w = in.u32("index bytes");
    if (w != 1 && w != 2 && w != 4) in.fail(12, "index bytes " + std::to_string(w) + " (expected 1, 2 or 4)");
    const std::uint32_t nv = in.u32("vertex count"), nf = in.u32("face count"), nh = in.u32("half-edge count");
    if (nv < 3 || nf < 2 || nh < 6) in.fail(16, "counts " + std::to_string(nv) + ", " + std::to_string(nf) + ", " +
                                                  std::to_string(nh) + " make no hull");
    const std::uint64_t widest = std::max({nv, nf, nh});
    if (w < 4 && widest > (std::uint64_t(1) << (8 * w)))
        in.fail(12, std::to_string(w) + "-byte indices cannot number " + std::to_string(widest) + " elements");
    const std::uint64_t body = std::uint64_t(nv) * 24 + std::uint64_t(nf) * (32 + w) + std::uint64_t(nh) * 4 * w + 4;
    const double tolerance = in.f64("tolerance");
    if (!std::isfinite(tolerance) || tolerance < 0) in.fail(28, "the tolerance is not a finite number >= 0");
    const Vec3 centroid = get_vec(in, "the centroid");
    if (body > in.left())
        in.fail(in.pos(), "truncated: " + std::to_string(nv) + " vertices, " + std::to_string(nf) + " faces and " +
                              std::to_string(nh) + " half-edges need " + std::to_string(body) + " bytes but " +
                              std::to_string(in.left()) + " are left");
    auto read = [&]<class Index>() { return CompactHull(read_body<Index>(in, nv, nf, nh, tolerance, centroid)); };
    CompactHull hull = w == 1 ? read.template operator()<std::uint8_t>()
                       : w == 2 ? read.template operator()<std::uint16_t>()
                                : read.template operator()<std::uint32_t>();
    const std::size_t crc_at = in.pos();
    const std::uint32_t stored = in.u32("checksum");
    if (stored != trace_bytes::crc32(bytes.substr(0, crc_at))) in.fail(crc_at, "checksum mismatch: the file is corrupted");
    if (in.left() != 0) in.fail(in.pos(), std::to_string(in.left()) + " trailing bytes after the checksum");
    return hull;
}

void write_compact_hull(const std::string& path, const CompactHull& hull) {
    OutputFile file(path);
    file.write(encode_compact_hull(hull));
    file.commit();
}

CompactHull read_compact_hull(const std::string& path) {
    std::string data;
    if (path == "-") {
        data.assign(std::istreambuf_iterator<char>(std::cin), std::istreambuf_iterator<char>{});
        return decode_compact_hull(data, "<stdin>");
    }
    std::ifstream file(path, std::ios::binary);
    if (!file) throw ReadError(path + ": cannot open: " + std::strerror(errno));
    data.assign(std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>{});
    if (file.bad()) throw ReadError(path + ": read error");
    return decode_compact_hull(data, path);
}

}  // namespace hullscope
