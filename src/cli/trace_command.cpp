// `hullscope trace FILE --out run.trace`: the run recorded for the replay engine and viewer.
#include "trace_command.hpp"

#include <chrono>
#include <cmath>
#include <iostream>
#include <stdexcept>
#include <string>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "hullscope/events.hpp"
#include "hullscope/point_io.hpp"
#include "hullscope/quickhull.hpp"
#include "hullscope/output_file.hpp"
#include "hullscope/trace_io.hpp"

#include "build_input.hpp"
#include "cli_checks.hpp"
#include "exit_codes.hpp"
#include "hull_summary.hpp"

namespace hullscope::cli {

namespace {

constexpr const char* kTraceDetail = R"(Builds the hull of FILE (any point format `hull` reads, or - for standard
input; or a trace file, whose input and options are built again) with every
event recorded, and writes the run to the trace file PATH:
the input points, their dimension, the options and the whole event stream, in
the versioned binary format of src/io/include/hullscope/trace_io.hpp. The
replay engine, `render` and the viewer open a trace as they open a point file.
A JSON-lines event stream written by another program (README "Event stream")
is written to the trace as it is, its events as recorded, not built again.
Prints one JSON line: the counts of `hull`, then events (their number), bytes
(the trace's size), ms (build time, the trace written as the build goes) and
out.)";


// A JSON-lines stream, another program's run as it told it: written to the trace as recorded.
int record_stream(const Trace& stream, const std::string& out) {
    const std::string bytes = encode_trace(stream.points, stream.input_dimension, stream.options, stream.log);
    try {
        write_trace(out, bytes);
    } catch (const WriteError& e) {
        std::cerr << "hullscope trace: " << e.what() << '\n';
        return kFailed;
    }
    const nlohmann::ordered_json line = {{"points", stream.points.size()}, {"dimension", stream.input_dimension},
                                         {"writer", stream.writer_version}, {"events", stream.log.size()},
                                         {"bytes", bytes.size()}, {"out", out}};
    std::cout << line.dump() << std::endl;
    return kDone;
}

}  // namespace

struct TraceCommand::Options {
    std::string input;
    std::string out;
    BuildSettings build;
};

TraceCommand::TraceCommand(CLI::App& app) : o_(std::make_unique<Options>()) {
    sub_ = app.add_subcommand("trace", "Record FILE's run (input, options, events) as a trace file for replay");
    sub_->footer(std::string(kTraceDetail) + "\n\n" + kExitCodesHelp);
    Options& o = *o_;
    sub_->add_option("FILE", o.input, "point file or trace, or - for standard input")->required();
    add_build_options(sub_, o.build, "distance below which a point counts as on a plane;\n"
                                "0 (the default) derives it from the coordinates");
    sub_->add_option("--out", o.out, "the trace file to write")->required()->option_text("PATH");
}

TraceCommand::~TraceCommand() = default;

int TraceCommand::run() const {
    const Options& o = *o_;
    BuildInput in;
    try {
        RunInput input = read_run_input(o.input);
        if (const auto* stream = std::get_if<Trace>(&input); stream && stream->from_stream) {
            if (o.build.any())
                return usage_error("trace", "--eps and --max-vertices apply to point files and traces; a stream is recorded as it is");
            return record_stream(*stream, o.out);
        }
        // A trace: its input and options, built again (re-recorded by this hullscope).
        in = build_input(std::move(input), o.build);
    } catch (const ReadError& e) {
        std::cerr << "hullscope: " << e.what() << '\n';
        return kBadInput;
    }
    // Each event is written as it is made: the run's events are never all held.
    Hull hull;
    std::size_t events = 0, bytes = 0;
    std::chrono::steady_clock::duration took{};
    try {
        TraceWriter writer(o.out, in.points, in.dimension, in.options);
        const auto t0 = std::chrono::steady_clock::now();
        hull = QuickHull3D().build(in.points, in.options, &writer);
        took = std::chrono::steady_clock::now() - t0;
        events = writer.events();
        bytes = writer.finish();
    } catch (const WriteError& e) {
        std::cerr << "hullscope trace: " << e.what() << '\n';
        return kFailed;
    }
    // The `hull` line, and what the trace holds.
    nlohmann::ordered_json line = hull_summary(hull, in.points.size(), in.dimension,
                                               std::chrono::duration<double, std::milli>(took).count());
    line["events"] = events;
    line["bytes"] = bytes;
    line["out"] = o.out;
    std::cout << line.dump() << std::endl;
    if (hull.status != HullStatus::Ok) {
        std::cerr << no_hull_message(hull) << '\n';
        return kNoHull;
    }
    return kDone;
}

}  // namespace hullscope::cli
