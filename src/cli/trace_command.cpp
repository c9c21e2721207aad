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
Prints one JSON line: the counts of `hull`, then events (their number), bytes
(the trace's size), ms (build time, the trace written as the build goes) and
out.)";

}  // namespace

struct TraceCommand::Options {
    std::string input;
    std::string out;
    double eps = 0;
};

TraceCommand::TraceCommand(CLI::App& app) : o_(std::make_unique<Options>()) {
    sub_ = app.add_subcommand("trace", "Record FILE's run (input, options, events) as a trace file for replay");
    sub_->footer(std::string(kTraceDetail) + "\n\n" + kExitCodesHelp);
    Options& o = *o_;
    sub_->add_option("FILE", o.input, "point file or trace, or - for standard input")->required();
    add_eps_option(sub_, o.eps, "distance below which a point counts as on a plane;\n"
                                "0 (the default) derives it from the coordinates");
    sub_->add_option("--out", o.out, "the trace file to write")->required()->option_text("PATH");
}

TraceCommand::~TraceCommand() = default;

bool TraceCommand::parsed() const { return sub_->parsed(); }

int TraceCommand::run() const {
    const Options& o = *o_;
    BuildInput in;
    try {
        // A trace: its input and options, built again (re-recorded by this hullscope).
        in = build_input(read_run_input(o.input), o.eps);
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
