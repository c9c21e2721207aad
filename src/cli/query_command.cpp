// `hullscope query HULL ...`: is a point inside, where does a ray enter and leave.
#include "query_command.hpp"

#include <fstream>
#include <iostream>
#include <iterator>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "hullscope/compact_hull.hpp"
#include "hullscope/hull_queries.hpp"
#include "hullscope/numbers.hpp"
#include "hullscope/point_io.hpp"

#include "build_input.hpp"
#include "cli_checks.hpp"
#include "exit_codes.hpp"
#include "hull_source.hpp"

namespace hullscope::cli {

namespace {

constexpr const char* kQueryDetail = R"(HULL is a .hull file (hull --out x.hull), an OFF or OBJ file with faces (a hull
made by any code, its faces taken as they are), or points (any point file, a
trace or a stream), whose hull is built now with --eps and --max-vertices.

A point is inside (below every face plane by more than the tolerance), on the
surface (within it of the plane it is farthest above) or outside; the answer
gives that largest signed distance and its face. A ray origin + t direction,
t >= 0, is trimmed against every plane: it enters at t = enter through
enter_face and leaves at t = exit through exit_face (an origin inside enters at
0 through face -1), or misses.

Prints one JSON line an answer, in the order asked (--point and --ray first,
then the files):
  {"point":[x,y,z],"side":"inside","distance":-0.25,"face":12}
  {"ray":[ox,oy,oz,dx,dy,dz],"hit":true,"enter":0.5,"exit":2.5,"enter_face":3,
   "exit_face":9,"enter_point":[...],"exit_point":[...]}
--compact answers from the compact hull made from it (the same planes, so the
same answers). --points FILE takes any point file; --rays FILE one ray a line,
six numbers separated by spaces or commas, '#' comments.)";

// "x,y,z" or six numbers for a ray; nothing when malformed or not finite.
std::optional<std::vector<double>> numbers(const std::string& text, std::size_t count) {
    std::vector<double> out;
    std::size_t start = 0;
    while (true) {
        const std::size_t comma = text.find(',', start);
        const std::optional<double> v = parse_real(std::string_view(text).substr(start, comma - start));
        if (!v || !std::isfinite(*v)) return std::nullopt;
        out.push_back(*v);
        if (comma == std::string::npos) break;
        start = comma + 1;
    }
    if (out.size() != count) return std::nullopt;
    return out;
}

nlohmann::json vec(Vec3 v) { return nlohmann::json::array({v.x, v.y, v.z}); }

nlohmann::ordered_json point_answer(Vec3 p, const PointQuery& q) {
    return {{"point", vec(p)}, {"side", point_side_name(q.side)}, {"distance", q.distance}, {"face", q.face}};
}

nlohmann::ordered_json ray_answer(Vec3 o, Vec3 d, const RayQuery& r) {
    nlohmann::ordered_json line = {{"ray", {o.x, o.y, o.z, d.x, d.y, d.z}}, {"hit", r.hit}};
    if (r.hit) {
        line["enter"] = r.enter, line["exit"] = r.exit;
        line["enter_face"] = r.enter_face, line["exit_face"] = r.exit_face;
        line["enter_point"] = vec(o + d * r.enter), line["exit_point"] = vec(o + d * r.exit);
    }
    return line;
}

// One ray a line: six numbers, separated by spaces and/or commas; '#' starts a comment.
std::vector<std::pair<Vec3, Vec3>> read_rays(const std::string& path) {
    std::ifstream file(path, std::ios::binary);
    if (!file) throw ReadError(path + ": cannot open: " + std::strerror(errno));
    std::vector<std::pair<Vec3, Vec3>> rays;
    std::string line;
    for (int number = 1; std::getline(file, line); ++number) {
        if (const std::size_t hash = line.find('#'); hash != std::string::npos) line.resize(hash);
        std::vector<double> v;
        std::size_t i = 0;
        while (i < line.size()) {
            while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r' || line[i] == ',')) ++i;
            std::size_t j = i;
            while (j < line.size() && line[j] != ' ' && line[j] != '\t' && line[j] != '\r' && line[j] != ',') ++j;
            if (j == i) break;
            const std::string word = line.substr(i, j - i);
            const std::optional<double> x = parse_real(word);
            if (!x || !std::isfinite(*x))
                throw ReadError(path + ":" + std::to_string(number) + ": '" + word + "' is not a finite number");
            v.push_back(*x);
            i = j;
        }
        if (v.empty()) continue;
        if (v.size() != 6)
            throw ReadError(path + ":" + std::to_string(number) + ": a ray is six numbers (ox oy oz dx dy dz), not " +
                            std::to_string(v.size()));
        rays.push_back({{v[0], v[1], v[2]}, {v[3], v[4], v[5]}});
    }
    if (file.bad()) throw ReadError(path + ": read error");
    return rays;
}

}  // namespace

struct QueryCommand::Options {
    std::string input, points_file, rays_file;
    std::vector<std::string> points, rays;
    bool compact = false;
    BuildSettings build;
};

QueryCommand::QueryCommand(CLI::App& app) : o_(std::make_unique<Options>()) {
    sub_ = app.add_subcommand("query", "Test points and rays against a hull: inside or out, where a ray enters and leaves");
    sub_->footer(std::string(kQueryDetail) + "\n\n" + kExitCodesHelp);
    Options& o = *o_;
    sub_->add_option("HULL", o.input, "a .hull file, an OFF/OBJ hull, or points to build")->required();
    sub_->add_option("--point", o.points, "a point x,y,z (repeatable)")->option_text("X,Y,Z");
    sub_->add_option("--ray", o.rays, "a ray ox,oy,oz,dx,dy,dz (repeatable)")->option_text("O,D");
    sub_->add_option("--points", o.points_file, "a file of points to test")->option_text("FILE");
    sub_->add_option("--rays", o.rays_file, "a file of rays, six numbers a line")->option_text("FILE");
    sub_->add_flag("--compact", o.compact, "answer from the compact hull made from it");
    add_build_options(sub_, o.build, "tolerance for points built now (0: derived from the data)");
}

QueryCommand::~QueryCommand() = default;

int QueryCommand::run() const {
    const Options& o = *o_;
    std::vector<Vec3> points;
    std::vector<std::pair<Vec3, Vec3>> rays;
    for (const std::string& p : o.points) {
        const auto v = numbers(p, 3);
        if (!v) return usage_error("query", "--point must be three finite numbers x,y,z, not '" + p + "'");
        points.push_back({(*v)[0], (*v)[1], (*v)[2]});
    }
    for (const std::string& r : o.rays) {
        const auto v = numbers(r, 6);
        if (!v) return usage_error("query", "--ray must be six finite numbers ox,oy,oz,dx,dy,dz, not '" + r + "'");
        rays.push_back({{(*v)[0], (*v)[1], (*v)[2]}, {(*v)[3], (*v)[4], (*v)[5]}});
    }
    if (points.empty() && rays.empty() && o.points_file.empty() && o.rays_file.empty())
        return usage_error("query", "nothing to ask: give --point, --ray, --points FILE or --rays FILE");
    HullSource source;
    try {
        source = load_hull_source(o.input, o.build);
    } catch (const NoHullError& e) {
        std::cerr << "hullscope query: " << e.what() << '\n';
        return kNoHull;
    }
    // Every file is read before the first answer: a bad one is an error, not half the answers.
    if (!o.points_file.empty()) {
        PointSet set = read_points(o.points_file);
        points.insert(points.end(), set.points.begin(), set.points.end());
    }
    if (!o.rays_file.empty()) {
        const auto more = read_rays(o.rays_file);
        rays.insert(rays.end(), more.begin(), more.end());
    }
    std::optional<CompactHull> made;
    if (o.compact && !source.compact) made = make_compact_hull(source.hull);
    const CompactHull* compact = source.compact ? &*source.compact : made ? &*made : nullptr;
    const double tolerance = source.hull.tolerance;
    for (const Vec3& p : points) {
        const PointQuery q = compact ? query_point(compact->planes(), p, tolerance) : query_point(source.hull, p, tolerance);
        std::cout << point_answer(p, q).dump() << '\n';
        if (!std::cout) return kFailed;  // main says why
    }
    for (const auto& [origin, direction] : rays) {
        const RayQuery r = compact ? query_ray(compact->planes(), origin, direction) : query_ray(source.hull, origin, direction);
        std::cout << ray_answer(origin, direction, r).dump() << '\n';
        if (!std::cout) return kFailed;
    }
    return kDone;
}

}  // namespace hullscope::cli
