// `hullscope validate HULL`: the properties every convex hull must have, on any hull.
#include "validate_command.hpp"

#include <iostream>
#include <string>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "hullscope/hull_properties.hpp"

#include "build_input.hpp"
#include "cli_checks.hpp"
#include "exit_codes.hpp"
#include "hull_source.hpp"

namespace hullscope::cli {

namespace {

constexpr const char* kValidateDetail = R"(HULL is a .hull file (hull --out x.hull), an OFF or OBJ file with faces (a hull
made by any code: its faces are taken as they are, each face's plane through
its vertices by Newell's normal), or points, whose hull is built now with --eps
and --max-vertices. Checks the properties the seed lists, on the hull alone:
  closed   every half-edge has a twin running back in another face, V-E+F = 2
  behind   every vertex on or behind every face's plane (within the limit)
  rays     random rays through the hull enter it once and leave it once
  outward  every face's normal points away from the centre of mass
  apart    neighbouring normals point away from each other (a convex edge)
The limit is --factor times the tolerance: the build's, a .hull file's, or for
a polygon file the one a build of its vertices would derive. A flat hull (a
polygon as two faces back to back) is checked for closed and behind only.

Prints one JSON line: "validate" ("passed" or "failed"), the source kind
(built, compact or polygons), vertices, faces, edges, rays, limit, and the
findings (property, detail, face, vertex, distance), each also on standard
error; exit 1 when any property fails.)";

}  // namespace

struct ValidateCommand::Options {
    std::string input;
    BuildSettings build;
    double factor = 4;
    std::size_t rays = 1000;
    std::uint64_t seed = 1;
};

ValidateCommand::ValidateCommand(CLI::App& app) : o_(std::make_unique<Options>()) {
    sub_ = app.add_subcommand("validate", "Check the properties every convex hull has, on any hull (yours too)");
    sub_->footer(std::string(kValidateDetail) + "\n\n" + kExitCodesHelp);
    Options& o = *o_;
    sub_->add_option("HULL", o.input, "a .hull file, an OFF/OBJ hull, or points to build")->required();
    add_build_options(sub_, o.build, "tolerance for points built now (0: derived from the data)");
    add_real_option(sub_, "--factor", o.factor, "distances are judged against K times the tolerance (default 4)", 0)
        ->option_text("K");
    add_whole_option(sub_, "--rays", o.rays, "random rays to shoot through the hull (default 1000)", 0, 100000000)
        ->option_text("N");
    add_seed_option(sub_, "--seed", o.seed, "seed of the rays (default 1)")->option_text("S");
}

ValidateCommand::~ValidateCommand() = default;

int ValidateCommand::run() const {
    const Options& o = *o_;
    HullSource source;
    try {
        source = load_hull_source(o.input, o.build);
    } catch (const NoHullError& e) {
        std::cerr << "hullscope validate: " << e.what() << '\n';
        return kNoHull;
    }
    PropertyOptions options;
    options.limit = o.factor * source.hull.tolerance;
    options.rays = o.rays;
    options.seed = o.seed;
    const PropertyReport report = check_hull_properties(source.hull, options);
    nlohmann::ordered_json line = {{"validate", report.ok() ? "passed" : "failed"},
                                   {"source", source.kind},
                                   {"vertices", source.hull.positions.size()},
                                   {"faces", source.hull.faces.size()},
                                   {"edges", source.hull.edges.size() / 2},
                                   {"rays", report.rays},
                                   {"flat", report.flat},
                                   {"limit", options.limit}};
    nlohmann::ordered_json findings = nlohmann::ordered_json::array();
    for (const PropertyFinding& f : report.findings) {
        std::cerr << "hullscope validate: " << f.property << ": " << f.detail << '\n';
        nlohmann::ordered_json j = {{"property", f.property}, {"detail", f.detail}};
        if (f.face >= 0) j["face"] = f.face;
        if (f.vertex >= 0) j["vertex"] = f.vertex;
        if (f.distance != 0) j["distance"] = f.distance;
        findings.push_back(std::move(j));
    }
    if (!report.ok()) line["findings"] = std::move(findings);
    std::cout << line.dump() << std::endl;
    return report.ok() ? kDone : kFailed;
}

}  // namespace hullscope::cli
