// `hullscope diff A [B]`: where two runs part, and how their hulls differ.
#include "diff_command.hpp"

#include <cmath>
#include <cstdio>
#include <iostream>
#include <numeric>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "hullscope/generators.hpp"
#include "hullscope/quickhull.hpp"
#include "hullscope/replay.hpp"
#include "hullscope/reduce/qhull_predicate.hpp"
#include "hullscope/run_diff.hpp"
#include "hullscope/text.hpp"
#include "hullscope/trace_io.hpp"

#include "build_input.hpp"
#include "cli_checks.hpp"
#include "exit_codes.hpp"
#include "hull_summary.hpp"

namespace hullscope::cli {

namespace {

constexpr const char* kDiffDetail = R"(Compares two runs event by event and names the first step where they part and
what differs there (another extreme point, another visible set, another
horizon or cone, a merge on one side only), then their final hulls: the
vertices of one that are no vertex of the other, each with its distance to
the other hull (> 0 outside it, the Euclidean distance to its surface; < 0
inside; within 4 tolerances it is marked within_tolerance: the two merely
merged differently there).

A and B are point files (built now), traces, or JSON-lines event streams from
any program (your own QuickHull, README "Event stream"). B's points are
matched to A's by their coordinates, B's faces to A's by their polygons, so
ids need not agree; decisions are compared by what they pick, never by the
distances they measured; event types only one run uses are left out (and
named). With A alone, B is A built again (a trace: its points rebuilt now, a
check that today's build still makes the recorded run), changed by:
  --eps E, --max-vertices K   another tolerance, a greedy limit
  --order reverse             the points in reverse order
  --order shuffle SEED        the points shuffled (the same seed, the same order)
  --scale S, --offset D       the points times S, moved by (D, D, D); an
                              explicit tolerance is scaled with them
--vs-qhull compares A's final hull with Qhull's (libqhull, plain "qhull") on
the same points instead.

Prints the comparison in words, or with --json one JSON object. Exit 0 when
the runs agree (no divergence, the same final vertices), 1 when they differ,
as diff(1) does.)";

// The program that made a run: a stream's writer (its first word), else hullscope.
std::string program(const Run& run) {
    return run.from_stream ? run.writer_version.substr(0, run.writer_version.find(' ')) : "hullscope";
}

nlohmann::ordered_json side_json(const Run& s, std::size_t events, std::size_t vertices) {
    return {{"source", s.source}, {"points", s.points.size()}, {"events", events}, {"vertices", vertices}};
}

nlohmann::ordered_json differences_json(const std::vector<HullVertexDifference>& diffs, bool b) {
    nlohmann::ordered_json out = nlohmann::ordered_json::array();
    for (const HullVertexDifference& v : diffs) {
        nlohmann::ordered_json j = {{"point", v.point}};
        if (b) j["point_a"] = v.point_a;
        j["distance"] = v.distance;
        j["within_tolerance"] = v.within_tolerance;
        out.push_back(std::move(j));
    }
    return out;
}

nlohmann::ordered_json diff_json(const Run& a, const Run& b, const RunDiff& d) {
    nlohmann::ordered_json j = {{"agree", d.agree()},
                                {"a", side_json(a, d.events_a, d.vertices_a)},
                                {"b", side_json(b, d.events_b, d.vertices_b)},
                                {"compared_events", d.compared}};
    if (d.divergence) {
        const Divergence& v = *d.divergence;
        j["divergence"] = {{"step_a", v.step_a}, {"step_b", v.step_b}, {"stage_a", v.stage_a},
                           {"stage_b", v.stage_b}, {"stage_name_a", v.stage_name_a}, {"stage_name_b", v.stage_name_b},
                           {"type_a", v.type_a}, {"type_b", v.type_b},
                           {"what", v.what},       {"detail", v.detail}};
    } else {
        j["divergence"] = nullptr;
    }
    j["only_types_a"] = d.only_types_a;
    j["only_types_b"] = d.only_types_b;
    if (d.unmapped_points) j["unmapped_points"] = d.unmapped_points;
    j["hulls"] = {{"same", d.same_hull()},
                  {"limit", d.limit},
                  {"only_in_a", differences_json(d.only_in_a, false)},
                  {"only_in_b", differences_json(d.only_in_b, true)}};
    return j;
}

// The same in words, for a person.
void print_diff(std::ostream& out, const Run& a, const Run& b, const RunDiff& d) {
    const auto side = [&](const char* name, const Run& s, bool is_b) {
        out << name << ": " << s.source << ": " << s.points.size() << " points, " << (is_b ? d.events_b : d.events_a)
            << " events, " << (is_b ? d.vertices_b : d.vertices_a) << " vertices\n";
    };
    side("A", a, false);
    side("B", b, true);
    if (!d.only_types_a.empty() || !d.only_types_b.empty()) {
        const auto list = [](const std::vector<std::string>& v) {
            std::string s;
            for (const auto& t : v) s += (s.empty() ? "" : ", ") + t;
            return s.empty() ? std::string("none") : s;
        };
        out << "Left out, used by one run only: " << list(d.only_types_a) << " (A), " << list(d.only_types_b)
            << " (B)\n";
    }
    if (d.unmapped_points) out << d.unmapped_points << " points of B are at no position of A (shown as ?)\n";
    if (const auto& v = d.divergence) {
        out << "The runs part at step " << v->step_a << " of A (" << v->stage_name_a << ") and step " << v->step_b
            << " of B (" << v->stage_name_b << "), after " << plural(d.compared, "event", "events") << " alike: " << v->what << ": "
            << v->detail << '\n';
    } else {
        out << "The runs agree: " << plural(d.compared, "event", "events") << " alike\n";
    }
    if (d.same_hull()) {
        out << "The final hulls have the same " << d.vertices_a << " vertices\n";
        return;
    }
    out << "The final hulls differ: " << d.only_in_a.size() << " vertices of A only, " << d.only_in_b.size()
        << " of B only (within tolerance: within " << number_text(d.limit) << " of the other hull)\n";
    const auto list = [&](const std::vector<HullVertexDifference>& diffs, const char* name, const char* other,
                          bool is_b) {
        const std::size_t shown = std::min<std::size_t>(diffs.size(), 20);
        for (std::size_t i = 0; i < shown; ++i) {
            const HullVertexDifference& v = diffs[i];
            out << "  " << name << "'s point " << v.point;
            if (is_b && v.point_a != v.point) out << " (A's " << (v.point_a >= 0 ? std::to_string(v.point_a) : "none") << ")";
            out << ": " << number_text(std::fabs(v.distance)) << (v.distance > 0 ? " outside " : " inside ") << other
                << "'s hull" << (v.within_tolerance ? " (within tolerance)" : "") << '\n';
        }
        if (diffs.size() > shown) out << "  and " << diffs.size() - shown << " more (--json lists them all)\n";
    };
    list(d.only_in_a, "A", "B", false);
    list(d.only_in_b, "B", "A", true);
}

nlohmann::ordered_json qhull_json(const Run& a, const reduce::QhullComparison& c) {
    nlohmann::ordered_json only_ours = nlohmann::ordered_json::array(), only_theirs = only_ours;
    for (const auto& v : c.differences)
        (v.hullscope_only ? only_ours : only_theirs).push_back({{"point", v.point}, {"distance", v.distance}});
    nlohmann::ordered_json j = {{"agree", c.agree()},   {"source", a.source},
                                {"points", a.points.size()}, {"dimension", c.dimension},
                                {"compared", c.compared}, {"qhull_ok", c.qhull_ok}};
    if (!c.qhull_ok) j["qhull_exit"] = c.qhull_exit, j["qhull_message"] = c.qhull_message;
    j["vertices_hullscope"] = c.ours;
    j["vertices_qhull"] = c.theirs;
    j["limit"] = c.limit;
    j["only_in_hullscope"] = std::move(only_ours);
    j["only_in_qhull"] = std::move(only_theirs);
    return j;
}

void print_qhull(std::ostream& out, const Run& a, const reduce::QhullComparison& c) {
    out << a.source << ": " << a.points.size() << " points\n";
    if (!c.compared) {
        out << "hullscope's hull is " << c.dimension << "-dimensional: nothing to compare with Qhull\n";
        return;
    }
    if (!c.qhull_ok) {
        out << "hullscope builds a " << c.dimension << "-D hull of " << c.ours << " vertices, Qhull none (exit "
            << c.qhull_exit << "): " << c.qhull_message << '\n';
        return;
    }
    if (c.differences.empty()) {
        out << "hullscope and Qhull agree: " << c.ours << " and " << c.theirs << " vertices, none farther than "
            << number_text(c.limit) << " from the other hull\n";
        return;
    }
    out << "hullscope and Qhull differ: " << c.ours << " and " << c.theirs << " vertices, " << c.differences.size()
        << " of one only farther than " << number_text(c.limit) << " from the other hull\n";
    for (std::size_t i = 0; i < std::min<std::size_t>(c.differences.size(), 20); ++i) {
        const auto& v = c.differences[i];
        out << "  point " << v.point << ": a vertex of " << (v.hullscope_only ? "hullscope's" : "Qhull's")
            << " hull only, " << number_text(std::fabs(v.distance)) << (v.distance > 0 ? " outside " : " inside ")
            << (v.hullscope_only ? "Qhull's" : "hullscope's") << '\n';
    }
}

}  // namespace

struct DiffCommand::Options {
    std::string a, b;
    BuildSettings build;
    std::vector<std::string> order;
    double scale = 1;
    double offset = 0;
    bool vs_qhull = false;
    bool json = false;
    bool changes() const { return build.any() || !order.empty() || scale != 1 || offset != 0; }
};

DiffCommand::DiffCommand(CLI::App& app) : o_(std::make_unique<Options>()) {
    sub_ = app.add_subcommand("diff", "Compare two runs step by step (or one with another setting, or with Qhull)");
    sub_->footer(std::string(kDiffDetail) + "\n\n" + kExitCodesHelp);
    Options& o = *o_;
    sub_->add_option("A", o.a, "a point file, trace or event stream; - for standard input")->required();
    sub_->add_option("B", o.b, "the run to compare it with (default: A built again, as the options change it)");
    add_build_options(sub_, o.build, "B's tolerance (A alone; 0: derived from the data)");
    sub_->add_option("--order", o.order, "B's points in another order: reverse, or shuffle SEED")
        ->expected(1, 2)
        ->option_text("reverse|shuffle SEED");
    add_real_option(sub_, "--scale", o.scale, "B's points times S (S > 0)", std::numeric_limits<double>::min())
        ->option_text("S");
    add_real_option(sub_, "--offset", o.offset, "B's points moved by (D, D, D)",
                    -std::numeric_limits<double>::infinity())
        ->option_text("D");
    sub_->add_flag("--vs-qhull", o.vs_qhull, "compare A's final hull with Qhull's on the same points");
    sub_->add_flag("--json", o.json, "one JSON object instead of sentences");
}

DiffCommand::~DiffCommand() = default;

int DiffCommand::run() const {
    const Options& o = *o_;
    std::uint64_t seed = 0;
    if (!o.order.empty()) {
        const bool reverse = o.order[0] == "reverse" && o.order.size() == 1;
        const bool shuffle = o.order[0] == "shuffle" && o.order.size() == 2;
        if (!reverse && !shuffle) return usage_error("diff", "--order takes 'reverse' or 'shuffle SEED'");
        if (shuffle)
            if (const std::string why = check_seed(o.order[1], &seed); !why.empty())
                return usage_error("diff", "--order shuffle: the seed " + why);
    }
    if (!o.b.empty() && (o.changes() || o.vs_qhull))
        return usage_error("diff", "--eps, --max-vertices, --order, --scale, --offset and --vs-qhull make B from A: "
                                   "give A alone");
    if (o.vs_qhull && o.changes())
        return usage_error("diff", "--vs-qhull compares A as it is: it takes no --eps, --order, --scale or --offset");

    Run a = open_run(o.a);  // a trace or stream as recorded, a point file built now
    if (o.vs_qhull) {
        HullOptions options = a.options;
        options.input_dimension = a.input_dimension;
        const Hull hull = QuickHull3D().build(a.points, options);
        if (hull.status != HullStatus::Ok) {
            std::cerr << no_hull_message(hull) << '\n';
            return kNoHull;
        }
        const reduce::QhullComparison c = reduce::compare_with_qhull(a.points, hull);
        if (o.json) std::cout << qhull_json(a, c).dump() << std::endl;
        else print_qhull(std::cout, a, c);
        return c.agree() ? kDone : kFailed;
    }

    DiffOptions options;
    Run b;
    if (!o.b.empty()) {
        b = open_run(o.b);
        options.b_to_a = map_points_by_position(a.points, b.points);
        options.same_program = !program(a).empty() && program(a) == program(b);
    } else {
        // B: A's points again, in the order and frame asked, built now.
        std::vector<int> order(a.points.size());
        std::iota(order.begin(), order.end(), 0);
        std::string how = "A built again";
        if (!o.order.empty() && o.order[0] == "reverse") {
            std::reverse(order.begin(), order.end());
            how += ", points reversed";
        } else if (!o.order.empty()) {
            gen::Rng rng(seed);
            for (std::size_t i = order.size(); i > 1; --i) std::swap(order[i - 1], order[rng.below(i)]);
            how += ", points shuffled (seed " + o.order[1] + ")";
        }
        const Vec3 offset{o.offset, o.offset, o.offset};
        std::vector<Vec3> points;
        points.reserve(order.size());
        for (int i : order) points.push_back(a.points[static_cast<std::size_t>(i)] * o.scale + offset);
        if (o.scale != 1) how += ", scaled by " + number_text(o.scale);
        if (o.offset != 0) how += ", moved by " + number_text(o.offset);
        HullOptions b_options = a.options;
        b_options.tolerance *= o.scale;  // an explicit tolerance goes with the points (0 stays derived)
        o.build.apply(b_options);
        if (o.build.eps > 0) how += ", --eps " + number_text(o.build.eps);
        if (o.build.max_vertices > 0) how += ", --max-vertices " + std::to_string(o.build.max_vertices);
        b = build_run(std::move(points), a.input_dimension, o.a + " (" + how + ")", b_options);
        options.b_to_a = std::move(order);
        options.scale = o.scale;
        options.offset = offset;
    }
    const RunDiff d = diff_runs({a.points, &a.log}, {b.points, &b.log}, options);
    if (o.json) std::cout << diff_json(a, b, d).dump() << std::endl;
    else print_diff(std::cout, a, b, d);
    return d.agree() ? kDone : kFailed;
}

}  // namespace hullscope::cli
