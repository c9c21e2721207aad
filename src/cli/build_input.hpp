// The points a command builds, and how: the one rule for point files and traces alike, and the
// options that say how (--eps, --max-vertices) on every command that builds.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include <CLI/CLI.hpp>

#include "hullscope/quickhull.hpp"
#include "hullscope/trace_io.hpp"
#include "hullscope/vec3.hpp"

#include "cli_checks.hpp"

namespace hullscope::cli {

// What the command line asks of a build; 0 leaves each to the data (or to a trace's record).
struct BuildSettings {
    double eps = 0;
    int max_vertices = 0;
    bool any() const { return eps > 0 || max_vertices > 0; }
    // Into options: what was given overrides what is there.
    void apply(HullOptions& options) const {
        if (eps > 0) options.tolerance = eps;
        if (max_vertices > 0) options.max_vertices = max_vertices;
    }
};

// A hull needs four vertices, so the limit starts there.
inline std::string check_max_vertices(const std::string& text) {
    const std::string why = check_whole(text, 4, INT32_MAX / 8);
    return why.empty() ? why : "a hull has at least 4 vertices: " + why;
}

inline void add_build_options(CLI::App* app, BuildSettings& settings, const std::string& eps_help) {
    add_eps_option(app, settings.eps, eps_help);
    app->add_option_function<std::string>(
           "--max-vertices",
           [&settings](const std::string& s) { settings.max_vertices = static_cast<int>(*parse_whole(s)); },
           "a greedy hull of at most K vertices: each iteration takes the\n"
           "point farthest above the hull, and the build stops at K\n"
           "vertices, the rest left outside (3-D runs; default: no limit)")
        ->check(CLI::Validator(check_max_vertices, ""))
        ->option_text("K");
}

struct BuildInput {
    std::vector<Vec3> points;
    int dimension = 3;  // of the input: 2 or 3
    HullOptions options;
};

// A point file's points with the tolerance derived from them and no vertex limit, unless the
// settings give them; a trace's input with its recorded options, the settings overriding them.
inline BuildInput build_input(RunInput input, const BuildSettings& settings) {
    BuildInput b;
    if (auto* trace = std::get_if<Trace>(&input)) {
        b.points = std::move(trace->points);
        b.dimension = trace->input_dimension;
        b.options = trace->options;
    } else {
        PointSet& set = std::get<PointSet>(input);
        b.points = std::move(set.points);
        b.dimension = set.dimension;
    }
    settings.apply(b.options);
    b.options.input_dimension = b.dimension;
    return b;
}

}  // namespace hullscope::cli
