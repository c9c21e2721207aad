// libFuzzer target: the trace reader on arbitrary bytes, and the replay of whatever it accepts.
//
// decode_trace may accept the bytes or throw ReadError; anything else is a finding: a crash or
// sanitizer report, a hang, another exception (bad_alloc from a lying count, ...), a ReadError
// that does not name the source, or an accepted trace the replay engine cannot walk: every step
// forward, then back from the middle, reading the faces and the horizon on the way. An accepted
// trace is also encoded again and decoded, and must give the same bytes (format 2 round-trips).
// Each input is read as it is and with its last four bytes made its checksum.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

#include "hullscope/point_io.hpp"  // ReadError
#include "hullscope/replay.hpp"
#include "hullscope/trace_io.hpp"

namespace {

[[noreturn]] void finding(const std::string& what) {
    std::fprintf(stderr, "fuzz_trace: %s\n", what.c_str());
    std::abort();
}

void check(std::string_view data) {
    hullscope::Trace t;
    try {
        t = hullscope::decode_trace(data, "fuzz");
    } catch (const hullscope::ReadError& e) {
        if (std::string_view(e.what()).substr(0, 4) != "fuzz") finding(std::string("the message does not name the source: ") + e.what());
        return;
    }
    const std::string again = hullscope::encode_trace(t.points, t.input_dimension, t.options, t.log);
    const hullscope::Trace back = hullscope::decode_trace(again, "fuzz-again");  // must not throw
    if (hullscope::encode_trace(back.points, back.input_dimension, back.options, back.log) != again)
        finding("a decoded trace does not encode to the same bytes twice");
    hullscope::Replay replay(std::move(t.points), std::move(t.log));
    while (replay.forward()) {
        (void)replay.state().faces();
        (void)replay.state().horizon();
    }
    replay.seek(replay.step_count() / 2);
    while (replay.back()) {
    }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* bytes, std::size_t size) {
    const std::string_view data(reinterpret_cast<const char*>(bytes), size);
    check(data);
    // And with the checksum made right, so that a mutation reaches the checks behind it (a
    // random flip is caught by the CRC first, every time).
    if (size >= 12) {
        std::string sealed(data);
        const std::uint32_t c = hullscope::trace_crc32(std::string_view(sealed).substr(0, size - 4));
        for (int i = 0; i < 4; ++i) sealed[size - 4 + static_cast<std::size_t>(i)] = static_cast<char>((c >> (8 * i)) & 0xFF);
        check(sealed);
    }
    return 0;
}
