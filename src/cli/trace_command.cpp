// `hullscope trace FILE --out run.trace`: the run recorded for the replay engine and viewer.
#include "trace_command.hpp"

#include "cli_checks.hpp"
#include "hull_summary.hpp"

#include <chrono>
#include <cmath>
#include <fstream>
#include <iostream>
#include <stdexcept>
#include <string>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "hullscope/events.hpp"
#include "hullscope/point_io.hpp"
#include "hullscope/quickhull.hpp"
#include "hullscope/trace_io.hpp"

namespace hullscope::cli {

namespace {

enum Exit : int { kDone = 0, kWriteFailed = 1, kUsage = 2, kBadInput = 3, kNoHull = 4 };

constexpr const char* kTraceDetail = R"(Builds the hull of FILE (any point format `hull` reads, or - for standard
input; or a trace file, whose input and options are built again) with every
event recorded, and writes the run to the trace file PATH:
the input points, their dimension, the options and the whole event stream, in
the versioned binary format of src/io/include/hullscope/trace_io.hpp. The
replay engine, `render` and the viewer open a trace as they open a point file.
Prints one JSON line: the counts of `hull`, then events (their number), bytes
(the trace's size), ms (build time, the trace written as the build goes) and
out.

Exit codes:
  0  done
  1  PATH could not be written (the message names it)
  2  bad usage: FILE or --out missing, --eps negative or not finite
  3  FILE cannot be read or is malformed (the message names the line, or for
     a trace the byte offset)
  4  no hull (no points, or the build failed; the message says which); the
     trace is still written, so that the failed run can be replayed)";

// The file's first bytes are the trace magic ("-", standard input, is read as points).
bool starts_as_trace(const std::string& path) {
    if (path == "-") return false;
    char head[8] = {};
    std::ifstream in(path, std::ios::binary);
    if (!in) return false;  // read_points names the file and the problem
    in.read(head, sizeof head);
    return is_trace(std::string_view(head, static_cast<std::size_t>(in.gcount())));
}

}  // namespace

struct TraceCommand::Options {
    std::string input;
    std::string out;
    double eps = 0;
};

TraceCommand::TraceCommand(CLI::App& app) : o_(std::make_unique<Options>()) {
    sub_ = app.add_subcommand("trace", "Record FILE's run (input, options, events) as a trace file for replay");
    sub_->footer(kTraceDetail);
    Options& o = *o_;
    sub_->add_option("FILE", o.input, "point file or trace, or - for standard input (points)")->required();
    sub_->add_option("--eps", o.eps, "distance below which a point counts as on a plane;\n"
                                     "0 (the default) derives it from the coordinates")
        ->check(CLI::Validator(cli::check_eps, ""))
        ->option_text("E");
    sub_->add_option("--out", o.out, "the trace file to write")->required()->option_text("PATH");
}

TraceCommand::~TraceCommand() = default;

bool TraceCommand::parsed() const { return sub_->parsed(); }

int TraceCommand::run() const {
    const Options& o = *o_;
    PointSet set;
    HullOptions options;
    const bool from_trace = starts_as_trace(o.input);  // asked once: the file could change
    try {
        if (from_trace) {
            // A trace: its input and options, built again (re-recorded by this hullscope).
            Trace t = read_trace(o.input);
            set.points = std::move(t.points);
            set.dimension = t.input_dimension;
            options = t.options;
        } else {
            set = read_points(o.input);
        }
    } catch (const ReadError& e) {
        std::cerr << "hullscope: " << e.what() << '\n';
        return kBadInput;
    }
    if (o.eps > 0 || !from_trace) options.tolerance = o.eps;  // 0: derived from the data
    options.input_dimension = set.dimension;
    // Each event is written as it is made: the run's events are never all held.
    Hull hull;
    std::size_t events = 0, bytes = 0;
    std::chrono::steady_clock::duration took{};
    try {
        TraceWriter writer(o.out, set.points, set.dimension, options);
        const auto t0 = std::chrono::steady_clock::now();
        hull = QuickHull3D().build(set.points, options, &writer);
        took = std::chrono::steady_clock::now() - t0;
        events = writer.events();
        bytes = writer.finish();
    } catch (const std::runtime_error& e) {
        std::cerr << "hullscope trace: " << e.what() << '\n';
        return kWriteFailed;
    }
    // The `hull` line, and what the trace holds.
    nlohmann::ordered_json line = hull_summary(hull, set.points.size(), set.dimension,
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
