// The byte encoding of the hull fuzzer's point sets, shared by fuzz_hull and fuzz_seeds.
//
// Byte 0 picks the decoding (mod 4); the rest is the payload:
//   0  raw:      24 bytes a point, three little-endian IEEE doubles, taken as they are: NaN,
//                infinities, subnormals, 1e300, -0.0 and exact duplicates all reach the builder.
//   1  lattice:  3 bytes a point, each a signed byte k giving the coordinate k / 8: small
//                integer grids, many duplicates, coplanar and collinear runs.
//   2  scaled:   header bytes s, o (then 3 bytes a point as in lattice): every coordinate is
//                (k / 8) * 2^(s - 128) + 2^(o - 64) * sign: lattices shrunk to 1e-38 or blown up
//                to 1e38, and far from the origin.
//   3  perturbed: header bytes s, p (then 6 bytes a point: three base bytes a, three offset
//                bytes b): (a / 8 + b * 2^-(p % 64)) * 2^(s - 128): near-duplicates,
//                near-coplanar and near-collinear sets at any scale.
// At most kMaxPoints points are decoded.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

#include "hullscope/vec3.hpp"

namespace hullscope::fuzz {

constexpr std::size_t kMaxPoints = 4096;

inline std::vector<Vec3> decode_points(const std::uint8_t* data, std::size_t size) {
    std::vector<Vec3> points;
    if (size == 0) return points;
    const int mode = data[0] % 4;
    std::size_t i = 1;
    auto byte = [&](std::size_t k) { return static_cast<int>(static_cast<std::int8_t>(data[k])); };
    if (mode == 0) {
        for (; i + 24 <= size && points.size() < kMaxPoints; i += 24) {
            double c[3];
            for (int k = 0; k < 3; ++k) {
                std::uint64_t bits = 0;
                for (int b = 0; b < 8; ++b) bits |= std::uint64_t{data[i + 8 * k + b]} << (8 * b);
                std::memcpy(&c[k], &bits, sizeof bits);
            }
            points.push_back({c[0], c[1], c[2]});
        }
    } else if (mode == 1) {
        for (; i + 3 <= size && points.size() < kMaxPoints; i += 3)
            points.push_back({byte(i) / 8.0, byte(i + 1) / 8.0, byte(i + 2) / 8.0});
    } else if (mode == 2) {
        if (size < 3) return points;
        const double scale = std::ldexp(1.0, static_cast<int>(data[1]) - 128);
        const int o = data[2];
        const double offset = (o & 1 ? -1.0 : 1.0) * std::ldexp(1.0, (o >> 1) - 64);
        for (i = 3; i + 3 <= size && points.size() < kMaxPoints; i += 3)
            points.push_back({byte(i) / 8.0 * scale + offset, byte(i + 1) / 8.0 * scale + offset,
                              byte(i + 2) / 8.0 * scale + offset});
    } else {
        if (size < 3) return points;
        const double scale = std::ldexp(1.0, static_cast<int>(data[1]) - 128);
        const double eps = std::ldexp(1.0, -(data[2] % 64));
        for (i = 3; i + 6 <= size && points.size() < kMaxPoints; i += 6) {
            double c[3];
            for (int k = 0; k < 3; ++k) c[k] = (byte(i + k) / 8.0 + byte(i + 3 + k) * eps) * scale;
            points.push_back({c[0], c[1], c[2]});
        }
    }
    return points;
}

}  // namespace hullscope::fuzz
