// `hullscope check RUN`: a run's event stream judged step by step as a hull.
#include "check_command.hpp"

#include <iostream>
#include <string>
#include <variant>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "hullscope/quickhull.hpp"
#include "hullscope/stream_check.hpp"
#include "hullscope/trace_io.hpp"

#include "build_input.hpp"
#include "cli_checks.hpp"
#include "exit_codes.hpp"

namespace hullscope::cli {

namespace {

constexpr const char* kCheckDetail = R"(Judges the run's event stream step by step, as a hull: RUN is a JSON-lines
stream written by any program (README "Event stream"; your own QuickHull, with
src/emit/hullscope_emit.h), a trace, or a point file (built now, with --eps).
At every event: whether it contradicts the state (a face made twice, deleted or
changed while not live, a point given to a face that is not live, a merge of
faces that are not live, a horizon that is not one closed loop). At the end of
every stage: every face's edges meet reverse edges (a 2-D polygon is one closed
loop), V - E + F = 2, every vertex within the limit of its face's plane, no
neighbour's vertex above a face's plane, no processed point above a face (all
by more than --factor times the stream's tolerance). At the end: a done event,
else how many input points are still outside the last hull.

Prints one JSON line: "check" ("passed" or "failed"), steps and stages judged,
and the finding (what, detail, step, stage, face, point, distance, limit); the
finding is said on standard error too, with its step.)";

}  // namespace

struct CheckCommand::Options {
    std::string input;
    BuildSettings build;
    double factor = 4;
};

CheckCommand::CheckCommand(CLI::App& app) : o_(std::make_unique<Options>()) {
    sub_ = app.add_subcommand("check", "Judge a run's event stream (yours, a trace's, a build's) step by step as a hull");
    sub_->footer(std::string(kCheckDetail) + "\n\n" + kExitCodesHelp);
    Options& o = *o_;
    sub_->add_option("RUN", o.input, "a JSON-lines stream, a trace or a point file; - for standard input")->required();
    add_build_options(sub_, o.build, "tolerance for a point file (0: derived from the data)");
    add_real_option(sub_, "--factor", o.factor, "distances are judged against K times the tolerance (default 4)", 0)
        ->option_text("K");
}

CheckCommand::~CheckCommand() = default;

int CheckCommand::run() const {
    const Options& o = *o_;
    RunInput input = read_run_input(o.input);  // ReadError: exit 3, in main
    std::vector<Vec3> points;
    EventLog built;
    const EventLog* log = &built;
    StreamCheckOptions options;
    if (auto* trace = std::get_if<Trace>(&input)) {
        points = std::move(trace->points);
        log = &trace->log;
        options.tolerance = trace->options.tolerance;
        if (o.build.any())
            return usage_error("check", "--eps and --max-vertices apply to point files; a stream is judged as recorded");
    } else {
        BuildInput in = build_input(std::move(input), o.build);
        QuickHull3D().build(in.points, in.options, &built);
        points = std::move(in.points);
    }
    options.factor = o.factor;
    const StreamCheckReport report = check_stream(points, *log, options);
    nlohmann::ordered_json line = {{"check", report.ok() ? "passed" : "failed"}, {"points", points.size()},
                                   {"steps", report.steps}, {"stages", report.stages}, {"finished", report.finished}};
    if (const auto& f = report.finding) {
        line["finding"] = {{"what", f->what}, {"detail", f->detail}, {"step", f->step}, {"stage", f->stage}};
        if (f->face >= 0) line["finding"]["face"] = f->face;
        if (f->point >= 0) line["finding"]["point"] = f->point;
        if (f->has_distance) line["finding"]["distance"] = f->distance, line["finding"]["limit"] = f->limit;
        if (f->what == "incomplete") line["still_outside"] = report.still_outside;
        std::cerr << "hullscope check: step " << f->step << " (stage " << f->stage << "): " << f->what << ": "
                  << f->detail << '\n';
    }
    std::cout << line.dump() << std::endl;
    return report.ok() ? kDone : kFailed;
}

}  // namespace hullscope::cli
