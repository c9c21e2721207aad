// `hullscope reduce IN --out MIN`: the smallest input that still shows a failure, for a person
// debugging degenerate input (hullscope's own build, or their own hull code through --test).
#include "reduce_command.hpp"

#include <algorithm>
#include <chrono>
#include <csignal>
#include <iostream>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "hullscope/output_file.hpp"
#include "hullscope/point_io.hpp"
#include "hullscope/point_writer.hpp"
#include "hullscope/reduce/predicates.hpp"
#include "hullscope/reduce/reduce.hpp"
#include "hullscope/trace_io.hpp"
#include "hullscope/validate.hpp"

#include "build_input.hpp"
#include "cli_checks.hpp"
#include "exit_codes.hpp"
#include "reduce_progress.hpp"

namespace hullscope::cli {

namespace {

constexpr const char* kReduceDetail = R"(Shrinks IN (a point file in any format `hull` reads, a trace, or - for standard
input), which must fail, to a small point set that still fails, and writes it
to MIN. Give one predicate, what "fails" means:
  --invalid [NAME]   `hull --check` finds a broken invariant (with NAME: the
                     first broken iteration's findings include NAME, one of
                     twin, next, face_loop, euler, convex, flat, outside,
                     conflict, shape, status)
  --status NAME      the build's status is NAME: failed or invalid
  --vertices-differ-from-qhull
                     a vertex of hullscope's hull or of Qhull's (plain
                     "qhull") that the other lacks lies more than 4
                     tolerances inside or outside the other's hull; or
                     Qhull finds no hull where hullscope finds a 3-D or 2-D
                     one
  --test 'CMD {}'    CMD, run by /bin/sh with {} the path of a file holding
                     the candidate, exits non-zero or is killed by a signal;
                     a run past --timeout is killed with its process group
                     and counts as passing (to seek a hang, run CMD under
                     timeout(1), whose exit status 124 then fails)
The reduction: delta debugging (ddmin) over the points, then each coordinate
rounded to as few significant digits as still fail, then exact duplicates
dropped, in rounds until the coordinates stop changing. MIN is 1-minimal: without
any one of its points, or with any one coordinate a digit shorter, it passes.
The same input and options give the same MIN.
MIN's format: --format, else MIN's extension (.off, .obj, .ply), else IN's,
else the qhull/rbox format; candidates for --test are written the same way,
so that MIN holds the very bytes CMD last failed on. --keep-ids adds each
point's index in IN: "x y z # id N" (PLY: a uint property id).
Prints one JSON line: points_before, points_after, digits_before and
digits_after (significant digits of all coordinates), duplicates_dropped,
rounds, runs (of the predicate, the check of IN and of MIN included), cached
(candidates seen again), seconds, predicate, ids (MIN's points' indices in
IN) and out; for --test also timeouts. Progress goes to standard error (a bar
on a terminal, else a line every 5 s). Ctrl-C stops: the smallest failing set
found so far is written, and the exit status is 1.)";

volatile std::sig_atomic_t g_interrupted = 0;

extern "C" void on_interrupt(int) { g_interrupted = 1; }

// SIGINT and SIGTERM noted while reducing (a second one ends the process as usual).
class InterruptGuard {
public:
    InterruptGuard() {
        g_interrupted = 0;
        struct sigaction action {};
        action.sa_handler = on_interrupt;
        sigemptyset(&action.sa_mask);
        action.sa_flags = SA_RESETHAND;
        sigaction(SIGINT, &action, &old_int_);
        sigaction(SIGTERM, &action, &old_term_);
    }
    ~InterruptGuard() {
        sigaction(SIGINT, &old_int_, nullptr);
        sigaction(SIGTERM, &old_term_, nullptr);
    }
    InterruptGuard(const InterruptGuard&) = delete;
    InterruptGuard& operator=(const InterruptGuard&) = delete;
    static bool interrupted() { return g_interrupted != 0; }

private:
    struct sigaction old_int_ {}, old_term_ {};
};

int usage(const std::string& message) { return usage_error("reduce", message); }

std::string invariant_list() {
    std::string out;
    for (std::string_view name : kInvariantNames) out += (out.empty() ? "" : ", ") + std::string(name);
    return out;
}

std::size_t total_digits(std::span<const Vec3> points, int dimension) {
    std::size_t digits = 0;
    for (const Vec3& p : points)
        for (int axis = 0; axis < dimension; ++axis) digits += static_cast<std::size_t>(reduce::significant_digits(component(p, axis)));
    return digits;
}

}  // namespace

struct ReduceCommand::Options {
    std::string input, out, invalid, status, test, format;
    double eps = 0;
    double timeout_s = 30;
    bool keep_ids = false, qhull = false;
    CLI::Option *invalid_opt, *status_opt, *test_opt, *timeout_opt;
};

ReduceCommand::ReduceCommand(CLI::App& app) : o_(std::make_unique<Options>()) {
    sub_ = app.add_subcommand("reduce", "Shrink a failing point set to a small one that still fails");
    sub_->footer(std::string(kReduceDetail) + "\n\n" + kExitCodesHelp);
    Options& o = *o_;
    // Checked in run(): `--invalid IN` takes IN as the invariant's name, which deserves a hint.
    sub_->add_option("IN", o.input, "point file or trace, or - for standard input");
    sub_->add_option("--out", o.out, "the reduced point set to write")->required()->option_text("MIN");
    sub_->add_flag("--keep-ids", o.keep_ids, "write each point's index in IN beside it");
    o.invalid_opt = sub_->add_option("--invalid", o.invalid, "fails: hull --check finds a broken invariant\n(NAME: that one)")
                        ->expected(0, 1)
                        ->option_text("[NAME]");
    o.status_opt = sub_->add_option("--status", o.status, "fails: the build's status is NAME (failed, invalid)")
                       ->option_text("NAME");
    sub_->add_flag("--vertices-differ-from-qhull", o.qhull, "fails: hullscope's and Qhull's vertices differ");
    o.test_opt = sub_->add_option("--test", o.test, "fails: CMD exits non-zero on the file {}")->option_text("'CMD {}'");
    o.timeout_opt = add_real_option(sub_, "--timeout", o.timeout_s, "--test: seconds a run may take (default 30)",
                                    0.001, 1e6)
                        ->option_text("S");
    sub_->add_option("--format", o.format, "MIN's and the candidates' format: qhull, off,\nobj or ply")
        ->option_text("FMT");
    add_eps_option(sub_, o.eps, "the tolerance of hullscope's builds; 0 (the\n"
                                "default) derives it from each candidate");
}

ReduceCommand::~ReduceCommand() = default;

namespace {

// What run() works with, once the options are checked: the predicate's kind and status (its
// invariant, command and timeout come from the options as they are), and the output format.
struct Plan {
    reduce::PredicateChoice choice;
    std::optional<PointWriteFormat> format;  // chosen; the input may still refuse it (2-D)
};

reduce::MadePredicate make_predicate(Plan plan, const ReduceCommand::Options& o, const BuildInput& in) {
    plan.choice.invariant = o.invalid;
    plan.choice.command = o.test;
    plan.choice.format = *plan.format;
    plan.choice.timeout_s = o.timeout_s;
    return reduce::make_predicate(plan.choice, in.options, in.dimension, &InterruptGuard::interrupted);
}

// The options, checked before anything is read; "" when they are fine, else the message.
std::string make_plan(const ReduceCommand::Options& o, Plan& plan) {
    const bool invalid = o.invalid_opt->count() > 0, by_status = o.status_opt->count() > 0,
               by_test = o.test_opt->count() > 0;
    if (o.input.empty())
        return std::string("IN is missing") +
               (invalid && !o.invalid.empty()
                    ? " (--invalid took '" + o.invalid + "' as an invariant's name: put --invalid after IN)"
                    : "");
    if (invalid + by_status + o.qhull + by_test != 1)
        return "give one predicate: --invalid, --status, --vertices-differ-from-qhull or --test";
    using Kind = reduce::PredicateChoice::Kind;
    plan.choice.kind = invalid ? Kind::Invalid : by_status ? Kind::Status : o.qhull ? Kind::Qhull : Kind::Test;
    if (invalid && !o.invalid.empty() &&
        std::find(kInvariantNames.begin(), kInvariantNames.end(), o.invalid) == kInvariantNames.end())
        return "--invalid: unknown invariant '" + o.invalid + "'; the invariants are " + invariant_list();
    if (by_status) {
        const HullStatus statuses[] = {HullStatus::Failed, HullStatus::Invalid};
        const auto it = std::find_if(std::begin(statuses), std::end(statuses),
                                     [&](HullStatus s) { return o.status == hull_status_name(s); });
        if (it == std::end(statuses)) return "--status: unknown status '" + o.status + "' (failed or invalid)";
        plan.choice.status = *it;
    }
    if (by_test && o.test.find("{}") == std::string::npos)
        return "--test: the command must hold {}, where the candidate file's path goes";
    if (!by_test && o.timeout_opt->count() > 0) return "--timeout applies to --test only";
    if (o.out == "-") return "--out must name a file: standard output carries the summary line";

    if (!o.format.empty()) {
        plan.format = point_write_format_named(o.format);
        if (!plan.format) return "--format: unknown format '" + o.format + "' (qhull, off, obj or ply)";
        if (const auto named = point_write_format_for_path(o.out); named && *named != *plan.format)
            return "--out '" + o.out + "' names " + point_write_format_name(*named) + " but --format is " + o.format;
    }
    if (!plan.format) plan.format = point_write_format_for_path(o.out);
    if (!plan.format) plan.format = point_write_format_for_path(o.input);
    if (!plan.format) plan.format = PointWriteFormat::Qhull;
    return "";
}

// The input must fail, or there is nothing to reduce: kDone when it does, else the exit code,
// having said why.
int check_input_fails(const reduce::MadePredicate& chosen, std::span<const Vec3> points, double timeout_s) {
    reduce::Predicate& predicate = *chosen.predicate;
    const reduce::CommandFails* command = chosen.command;
    bool fails = false;
    try {
        fails = predicate.fails(points);
    } catch (const reduce::Interrupted&) {
        std::cerr << "hullscope reduce: interrupted before the input was checked; nothing written\n";
        return kFailed;
    }
    if (command && command->last_run().not_run())
        return usage("--test: the shell could not run the command (" + command->last_run().describe() +
                     "): " + command->command_line() + "\n" + command->output_tail(600));
    if (command && command->last_run().timed_out)
        return usage("the input does not fail: the command ran past --timeout " + shortest_decimal(timeout_s) +
                     " s and was killed, which counts as passing (raise --timeout; to seek a hang, run the "
                     "command under timeout(1))");
    if (!fails)
        return usage("the input does not fail: " + predicate.passing_means() + " (" + predicate.last_finding() +
                     "); there is nothing to reduce");
    std::cerr << "hullscope reduce: the input fails (" << predicate.last_finding() << "); reducing "
              << points.size() << " points\n";
    return kDone;
}

// The summary line on standard output and the closing sentence on standard error; the exit
// code.
int report(const ReduceCommand::Options& o, const Plan& p, const reduce::MadePredicate& chosen, const BuildInput& in,
           const reduce::ReduceResult& result, std::size_t runs, double seconds, bool min_fails) {
    const reduce::Candidate& smallest = result.smallest;
    const reduce::Predicate& predicate = *chosen.predicate;
    nlohmann::ordered_json line = {{"points_before", in.points.size()},
                                   {"points_after", smallest.points.size()},
                                   {"digits_before", total_digits(in.points, in.dimension)},
                                   {"digits_after", total_digits(smallest.points, in.dimension)},
                                   {"duplicates_dropped", result.duplicates_dropped},
                                   {"rounds", result.rounds},
                                   {"runs", runs},
                                   {"cached", result.cached},
                                   {"seconds", seconds},
                                   {"predicate", reduce::predicate_kind_name(p.choice.kind)}};
    if (chosen.command) line["timeouts"] = chosen.command->timeouts();
    if (result.interrupted) line["interrupted"] = true;
    line["ids"] = smallest.ids;
    line["out"] = o.out;
    std::cout << line.dump() << std::endl;

    if (result.interrupted) {
        std::cerr << "hullscope reduce: interrupted; wrote the smallest failing set found so far, "
                  << smallest.points.size() << " of " << in.points.size() << " points, to " << o.out << '\n';
        return kFailed;
    }
    if (!min_fails) {
        std::cerr << "hullscope reduce: the result passed when run again (" << predicate.last_finding()
                  << "): the predicate does not give the same answer for the same points; " << o.out
                  << " holds the last set that failed\n";
        return kFailed;
    }
    std::cerr << "hullscope reduce: " << smallest.points.size() << " of " << in.points.size()
              << " points still fail (" << predicate.last_finding() << ")\n";
    return kDone;
}

}  // namespace

int ReduceCommand::run() const {
    const Options& o = *o_;
    Plan p;
    if (const std::string problem = make_plan(o, p); !problem.empty()) return usage(problem);

    const BuildInput in = build_input(read_run_input(o.input), BuildSettings{o.eps, 0});  // a ReadError: main says it, exit 3
    if (!point_write_format_holds(*p.format, in.dimension))
        return usage(std::string("a 2-D input is written in the qhull/rbox format, not ") +
                     point_write_format_name(*p.format) + " (which holds 3-D points)");
    std::unique_ptr<OutputFile> out;
    try {
        out = std::make_unique<OutputFile>(o.out);  // refused now, not after the reduction
    } catch (const WriteError& e) {
        std::cerr << "hullscope reduce: " << e.what() << '\n';
        return kFailed;
    }

    InterruptGuard guard;
    const reduce::MadePredicate chosen = make_predicate(p, o, in);
    reduce::Predicate& predicate = *chosen.predicate;
    const auto t0 = std::chrono::steady_clock::now();
    if (const int refused = check_input_fails(chosen, in.points, o.timeout_s); refused != kDone) return refused;

    reduce::ReduceResult result;
    {
        ReduceProgress progress(in.points.size());
        reduce::ReduceOptions options;
        options.dimension = in.dimension;
        options.on_progress = [&](const reduce::Progress& step) { progress.update(step); };
        result = reduce::reduce(reduce::Candidate{in.points, {}},
                                [&](std::span<const Vec3> pts) {
                                    if (InterruptGuard::interrupted()) throw reduce::Interrupted{};
                                    return predicate.fails(pts);
                                },
                                options);
    }
    const reduce::Candidate& smallest = result.smallest;
    std::size_t runs = result.runs + 1;  // and the input's

    // MIN checked once more: it must fail now, or the predicate is not deterministic.
    bool min_fails = true;
    if (!result.interrupted) {
        try {
            min_fails = predicate.fails(smallest.points);
            ++runs;
        } catch (const reduce::Interrupted&) {
            result.interrupted = true;
        }
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

    try {
        out->write(encode_points(smallest.points, in.dimension, *p.format,
                                 o.keep_ids ? std::span<const std::size_t>(smallest.ids) : std::span<const std::size_t>()));
        out->commit();
    } catch (const WriteError& e) {
        std::cerr << "hullscope reduce: " << e.what() << '\n';
        return kFailed;
    }

    return report(o, p, chosen, in, result, runs, seconds, min_fails);
}

}  // namespace hullscope::cli
