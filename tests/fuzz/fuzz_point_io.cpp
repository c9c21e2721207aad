// libFuzzer target: the point readers on arbitrary bytes.
//
// Every input is parsed once in each PointFormat (Detect, Text, Off, Obj, Ply). A reader may
// accept the bytes or throw ReadError; anything else is a finding: a crash or sanitizer report,
// a hang (-timeout), another exception (bad_alloc from a lying header, length_error, ...), or
// an accepted set that breaks the readers' promises (a non-finite coordinate, a dimension other
// than 2 or 3, a 2-D point with z != 0, a wrong source name).
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

#include "hullscope/point_io.hpp"

namespace {

[[noreturn]] void finding(const char* format_name, const std::string& what) {
    std::fprintf(stderr, "fuzz_point_io: format %s: %s\n", format_name, what.c_str());
    std::abort();
}

void check(std::string_view data, hullscope::PointFormat format, const char* name) {
    hullscope::PointSet set;
    try {
        set = hullscope::parse_points(data, "fuzz", format);
    } catch (const hullscope::ReadError& e) {
        std::string_view m = e.what();
        if (m.substr(0, 4) != "fuzz") finding(name, "the message does not name the source: " + std::string(m));
        return;
    }
    // Any other exception escapes, and libFuzzer reports it as a crash.
    if (set.source != "fuzz") finding(name, "source is '" + set.source + "'");
    if (set.dimension != 2 && set.dimension != 3) finding(name, "dimension " + std::to_string(set.dimension));
    for (std::size_t i = 0; i < set.points.size(); ++i) {
        const hullscope::Vec3& p = set.points[i];
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
            finding(name, "point " + std::to_string(i) + " is not finite");
        if (set.dimension == 2 && p.z != 0) finding(name, "2-D point " + std::to_string(i) + " has z != 0");
    }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* bytes, std::size_t size) {
    std::string_view data(reinterpret_cast<const char*>(bytes), size);
    check(data, hullscope::PointFormat::Detect, "Detect");
    check(data, hullscope::PointFormat::Text, "Text");
    check(data, hullscope::PointFormat::Off, "Off");
    check(data, hullscope::PointFormat::Obj, "Obj");
    check(data, hullscope::PointFormat::Ply, "Ply");
    // format_for_path on the bytes as a name: must not throw on any string (paths are arbitrary).
    if (size < 256 && data.find('\0') == std::string_view::npos) (void)hullscope::format_for_path(std::string(data));
    return 0;
}
