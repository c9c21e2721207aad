// The hullscope command: hulls, event streams and a demo, from the shell.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <new>
#include <optional>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "hullscope/event_json.hpp"
#include "hullscope/events.hpp"
#include "hullscope/catalogue.hpp"
#include "hullscope/compact_hull.hpp"
#include "hullscope/hull_io.hpp"
#include "hullscope/output_file.hpp"
#include "hullscope/point_io.hpp"
#include "hullscope/quickhull.hpp"
#include "hullscope/trace_io.hpp"
#include "hullscope/validate.hpp"

#include "build_input.hpp"
#include "check_command.hpp"
#include "diff_command.hpp"
#include "edit_command.hpp"
#include "query_command.hpp"
#include "validate_command.hpp"
#include "cli_checks.hpp"
#include "exit_codes.hpp"
#include "hull_summary.hpp"
#include "gen_command.hpp"
#include "reduce_command.hpp"
#include "render_command.hpp"
#include "trace_command.hpp"
#include "view_command.hpp"

namespace {

using namespace hullscope;

using cli::kDone, cli::kFailed, cli::kUsage, cli::kBadInput, cli::kNoHull;

constexpr const char* kFooter = R"(Input: "-" reads standard input. The format is chosen by the extension (.off,
.obj, .ply, any case), else by content:
  OFF          OFF, COFF, NOFF, ...: "nv nf ne", then one vertex a line; numbers
               after x y z (colours, normals) are skipped, faces ignored
  OBJ          the "v x y z [w]" lines; every other line is ignored
  PLY          format ascii 1.0 or binary_little_endian 1.0: the vertex
               element's x, y, z (float or double); other properties and
               elements are skipped; big-endian is not supported
  qhull/rbox   the dimension (an optional comment may follow it, as rbox writes
               "3 rbox 100 D3"), the point count, then one point a line
  plain text   one point a line, 2 or 3 coordinates separated by spaces and/or
               commas; '#' starts a comment; 6 numbers a line (CGAL's .xyz,
               .pwn: "x y z nx ny nz") are points with normals, normals dropped
2-D points are read with z = 0 (and so have no 3-D hull).
)";

struct Options {
    std::string input;
    cli::BuildSettings build;
    std::string out;
    bool check = false;
    bool compact = false;
    int repeat = 1;
};

// Builds `repeat` times; the median wall time, not the mean, so one slow run does not count.
Hull timed_build(std::span<const Vec3> points, const HullOptions& options, int repeat, double& ms) {
    QuickHull3D qh;
    Hull hull;
    std::vector<double> times;
    for (int i = 0; i < repeat; ++i) {
        auto t0 = std::chrono::steady_clock::now();
        hull = qh.build(points, options);
        auto t1 = std::chrono::steady_clock::now();
        times.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
    }
    std::sort(times.begin(), times.end());
    std::size_t n = times.size();
    ms = n % 2 ? times[n / 2] : (times[n / 2 - 1] + times[n / 2]) / 2;
    return hull;
}

int no_hull(const Hull& hull) {
    std::cerr << cli::no_hull_message(hull) << '\n';
    return kNoHull;
}

int run_hull(const Options& o) {
    const cli::BuildInput in = cli::build_input(read_run_input(o.input), o.build);
    double ms = 0;
    Hull hull = timed_build(in.points, in.options, o.repeat, ms);
    auto line = cli::hull_summary(hull, in.points.size(), in.dimension, ms);
    if (hull.status != HullStatus::Ok) {
        std::cout << line.dump() << std::endl;
        return no_hull(hull);
    }
    // A lower-dimensional input is reported, not refused: what was found, in one sentence.
    if (hull.fallback != Fallback::None) std::cerr << "hullscope: " << hull.message << '\n';
    bool checked_ok = true;
    if (o.check) {
        const StepwiseCheck check = check_build(in.points, in.options);
        checked_ok = check.ok();
        line["check"] = checked_ok ? "passed" : "failed";
        if (checked_ok) {
            line["checked_iterations"] = check.checked;
        } else {
            // The finding, in the line and on stderr; the hull is still written, to be looked at.
            nlohmann::ordered_json findings = nlohmann::ordered_json::array();
            for (const ValidationIssue& issue : check.issues) {
                std::cerr << "check failed at iteration " << check.broken_iteration << ": " << issue.invariant
                          << ": " << issue.detail << '\n';
                nlohmann::ordered_json finding = {{"invariant", issue.invariant}, {"detail", issue.detail}};
                if (issue.face >= 0) finding["face"] = issue.face;
                if (issue.point >= 0) finding["point"] = issue.point;
                if (!std::isnan(issue.distance)) finding["distance"] = issue.distance, finding["limit"] = issue.limit;
                findings.push_back(std::move(finding));
            }
            line["check_iteration"] = check.broken_iteration;
            line["check_findings"] = std::move(findings);
        }
    }
    if (o.compact) {
        // What a game would keep, beside the same hull with 32-bit indices.
        if (hull.faces.empty()) {
            std::cerr << "hullscope hull: --compact: the hull has no faces (a segment or a point)\n";
        } else {
            const CompactHull c = make_compact_hull(hull);
            line["compact_bytes"] = c.bytes();
            line["compact_index_bytes"] = c.index_bytes();
            line["bytes_with_32_bit_indices"] = c.bytes_with_32_bit_indices();
        }
    }
    if (!o.out.empty()) write_hull_file(o.out, hull);
    std::cout << line.dump() << std::endl;
    return checked_ok ? kDone : kFailed;
}

// The run as a JSON-lines stream (event_json.hpp): the header with the points, then the events,
// named in the words of the run's dimension; stopping at the first line that cannot be written
// (main says why).
void print_stream(std::span<const Vec3> points, int input_dimension, const HullOptions& options, const EventLog& log) {
    std::cout << stream_header_json(points, input_dimension, options).dump() << '\n';
    int dimension = 3;
    for (const Event& event : log.events()) {
        if (const auto* d = std::get_if<DimensionEvent>(&event)) dimension = d->dimension;
        std::cout << event_to_json(event, dimension).dump() << '\n';
        if (!std::cout) return;
    }
}

// A trace's events as recorded; a point file's as its build makes them now.
int run_events(const Options& o) {
    RunInput input = read_run_input(o.input);
    if (const auto* trace = std::get_if<Trace>(&input)) {
        if (o.build.any())
            return cli::usage_error("events", "--eps and --max-vertices apply to point files; a trace's events are as recorded");
        print_stream(trace->points, trace->input_dimension, trace->options, trace->log);
        return kDone;
    }
    const cli::BuildInput in = cli::build_input(std::move(input), o.build);
    EventLog log;
    Hull hull = QuickHull3D().build(in.points, in.options, &log);
    print_stream(in.points, in.dimension, in.options, log);
    return hull.status == HullStatus::Ok ? kDone : no_hull(hull);
}

std::string format_vec(Vec3 v) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "(%.6g, %.6g, %.6g)", v.x, v.y, v.z);
    return buf;
}

int run_demo() {
    std::vector<Vec3> points = gen::demo_points();
    double ms = 0;
    Hull hull = timed_build(points, {}, 1, ms);
    std::cout << "hullscope demo: the hull of " << points.size()
              << " points, a 5x5x5 lattice on [-1,1]^3 plus 64 random points inside it\n";
    if (hull.status != HullStatus::Ok) return no_hull(hull);
    std::cout << "hull: " << hull.vertices.size() << " vertices, " << hull.faces.size() << " faces, "
              << hull.edge_count() << " edges after " << hull.iterations << " iterations, "
              << hull.merges << " merges, " << hull.inverted_repairs << " inverted repairs\n";
    char tolerance[32];
    std::snprintf(tolerance, sizeof tolerance, "%.3g", hull.tolerance);
    std::cout << "tolerance: " << tolerance << '\n';
    std::cout << "vertices (input index: position):\n";
    for (std::size_t i = 0; i < hull.vertices.size(); ++i)
        std::cout << "  " << hull.vertices[i] << ": " << format_vec(hull.positions[i]) << '\n';
    std::cout << "faces (input indices, counter-clockwise seen from outside):\n";
    for (std::size_t f = 0; f < hull.faces.size(); ++f) {
        std::cout << "  face " << f << ":";
        for (int v : hull.faces[f].vertices) std::cout << ' ' << hull.vertices[v];
        std::cout << "   normal " << format_vec(hull.faces[f].plane.normal) << '\n';
    }
    std::cout << cli::hull_summary(hull, points.size(), 3, ms).dump() << std::endl;
    return kDone;
}

std::string check_out(const std::string& path) {
    if (hull_file_extension_known(path)) return "";
    return "'" + path + "': the extension must be .off, .obj, .json or .hull";
}

constexpr const char* kHullDetail = R"(Prints one JSON line:
  points, dimension (of the input: 2 or 3), affine_dimension (of the points:
  0 to 3), vertices, faces, edges, merges, inverted_repairs, iterations,
  tolerance, ms (median build time, reading and writing excluded), status
  ("ok", or why there is no hull); with --check also "check": "passed" and
  checked_iterations; with --max-vertices, when the limit stopped the build,
  "stop": "vertex_limit", outside_points, max_error and max_error_point; with
  --compact, compact_bytes, compact_index_bytes (1, 2 or 4) and
  bytes_with_32_bit_indices.
)";

constexpr const char* kEventsDetail = R"(Prints the run as a JSON-lines event stream (README "Event stream"): a header
line with the points and options, then one event a line in the order the
algorithm makes them: a stage event where each step begins (the setup, each
iteration, the finish), the decisions (the simplex search, the extreme point,
the visible faces, the horizon, merge tests, inverted faces) and the mutations
that follow them (faces created, changed and deleted with their planes, points
moved). The same input gives the same lines, byte for byte. `view`, `render`,
`trace` and `check` read such a stream back. FILE may also be a trace or a
stream: its events are printed as recorded, and --eps and --max-vertices are
refused.
)";

constexpr const char* kDemoDetail = R"(The points: a 5x5x5 lattice on [-1,1]^3, whose faces are full of coplanar
points, and 64 random points inside. Prints the hull's vertices and faces,
then the JSON line of `hull`.
)";

void add_file_and_eps(CLI::App* sub, Options& o) {
    sub->add_option("FILE", o.input, "point file, or - for standard input")->required();
    cli::add_build_options(sub, o.build, "distance below which a point counts as on a plane;\n"
                                    "0 (the default) derives it from the coordinates");
}

// CLI11 would call an unknown subcommand an unexpected argument; say what was meant, naming
// the subcommands the app has.
bool known_subcommand(CLI::App& app, const std::string& name) {
    std::vector<std::string> names;
    for (const CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) names.push_back(sub->get_name());
    if (std::find(names.begin(), names.end(), name) != names.end()) return true;
    std::string list;
    for (std::size_t i = 0; i < names.size(); ++i)
        list += (i == 0 ? "" : i + 1 == names.size() ? " or " : ", ") + names[i];
    std::cerr << "hullscope: unknown subcommand '" << name << "' (expected " << list << "; see hullscope --help)\n";
    return false;
}

int run(int argc, char** argv) {

    CLI::App app{"hullscope: a step-through debugger for the QuickHull convex hull algorithm.\n"
                 "Without a subcommand it opens the viewer on the built-in demo (`view`).",
                 "hullscope"};
    app.footer(std::string(kFooter) + "\n\n" + cli::kExitCodesHelp);
    app.require_subcommand(0, 1);

    Options o;
    CLI::App* hull = app.add_subcommand("hull", "Build the hull of FILE, print one JSON line of counts and time");
    hull->footer(std::string(kHullDetail) + "\n" + kFooter + "\n\n" + cli::kExitCodesHelp);
    add_file_and_eps(hull, o);
    hull->add_option("--out", o.out, "also write the hull to PATH: .off, .obj, .json, or .hull (compact)")
        ->check(CLI::Validator(check_out, ""))
        ->option_text("PATH");
    hull->add_flag("--check", o.check,
                   "build step by step, validate every invariant after each\n"
                   "iteration and the finished hull against all points;\n"
                   "exit 1 on the first failure");
    hull->add_flag("--compact", o.compact,
                   "report the size of the compact hull (8-bit indices up to\n"
                   "256 vertices, faces and half-edges) beside 32-bit indices");
    cli::add_whole_option(hull, "--repeat", o.repeat, "build N times, report the median time (default 1)", 1, 1000000)
        ->option_text("N");

    CLI::App* events = app.add_subcommand("events", "Print every event of the build (or of a trace), one JSON object a line");
    events->footer(std::string(kEventsDetail) + "\n" + kFooter + "\n\n" + cli::kExitCodesHelp);
    add_file_and_eps(events, o);

    // The other subcommands, each in src/cli/NAME_command.cpp (view also in ui/, reduce in src/reduce/).
    const cli::ViewCommand view(app);
    std::vector<std::unique_ptr<cli::Command>> commands;
    commands.push_back(std::make_unique<cli::GenCommand>(app));
    commands.push_back(std::make_unique<cli::TraceCommand>(app));
    commands.push_back(std::make_unique<cli::CheckCommand>(app));
    commands.push_back(std::make_unique<cli::RenderCommand>(app));
    commands.push_back(std::make_unique<cli::QueryCommand>(app));
    commands.push_back(std::make_unique<cli::ValidateCommand>(app));
    commands.push_back(std::make_unique<cli::ReduceCommand>(app));
    commands.push_back(std::make_unique<cli::DiffCommand>(app));
    commands.push_back(std::make_unique<cli::EditCommand>(app));

    CLI::App* demo = app.add_subcommand("demo", "Print the hull of the built-in demo point set");
    demo->footer(std::string(kDemoDetail) + "\n" + kFooter + "\n\n" + cli::kExitCodesHelp);
    if (argc > 1 && argv[1][0] != '-' && !known_subcommand(app, argv[1])) return kUsage;

    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        // Help is a success; every other parse error is bad usage, whatever CLI11's own code.
        return app.exit(e) == 0 ? kDone : kUsage;
    }

    try {
        if (hull->parsed()) return run_hull(o);
        if (events->parsed()) return run_events(o);
        for (const auto& command : commands)
            if (command->parsed()) return command->run();
        if (demo->parsed()) return run_demo();
        return view.run();  // `view`, or no subcommand: the demo in the viewer
    } catch (const ReadError& e) {
        std::cerr << "hullscope: " << e.what() << '\n';
        return kBadInput;
    }
}

}  // namespace

int main(int argc, char** argv) {
    // Nothing a user feeds in may crash the program: whatever escapes is reported, with a code.
    capture_stdout();
    int code = kFailed;
    try {
        code = run(argc, argv);
    } catch (const std::bad_alloc&) {
        std::cerr << "hullscope: out of memory\n";
    } catch (const std::exception& e) {
        std::cerr << "hullscope: " << e.what() << '\n';
    }
    // Whatever was printed must have arrived: a full disk is a failure, said, not a short file.
    if (const std::string error = finish_stdout(); !error.empty()) {
        std::cerr << "hullscope: " << error << '\n';
        if (code == kDone) code = kFailed;
    }
    return code;
}
