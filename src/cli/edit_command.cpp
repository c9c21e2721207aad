// `hullscope edit POINTS --script edits.txt`: the script read and checked whole, then run on an
// EditableHull, the hull (or the pieces of a split or fracture) and a trace written.
#include "edit_command.hpp"

#include <chrono>
#include <climits>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "hullscope/editable_hull.hpp"
#include "hullscope/hull_io.hpp"
#include "hullscope/numbers.hpp"
#include "hullscope/output_file.hpp"
#include "hullscope/point_io.hpp"
#include "hullscope/trace_io.hpp"

#include "build_input.hpp"
#include "exit_codes.hpp"
#include "hull_source.hpp"
#include "output_paths.hpp"

namespace hullscope::cli {

namespace {

constexpr const char* kEditDetail = R"(POINTS is a point file or a trace (its input and tolerance). The script has one
edit a line; '#' starts a comment, blank lines are skipped:
  add X Y Z          add a point; it takes the next free id (ids are the input
                     indices, never reused)
  remove ID          remove a point (a vertex: only its hole is closed, or the
                     hull is rebuilt where that cannot be done exactly; any
                     other point: bookkeeping only)
  move ID X Y Z      remove ID and add X Y Z in one edit (the next free id)
  merge FILE         add every point of a point file, or every vertex of a hull
                     (.hull, or OFF/OBJ), relative to the script
  split NX NY NZ D   cut the hull by the plane NX*x + NY*y + NZ*z = D into its
                     two convex pieces (the last line of a script)
  fracture N SEED    N Voronoi cells of N seed points drawn inside the hull
                     from SEED (the last line of a script)
An inside add, and a removal of a point that is not a vertex, cost only
bookkeeping; an outside add is one QuickHull iteration on the hull. The whole
script is checked before any edit: a bad line is refused as a bad input file
is, "FILE:LINE: problem", exit 3; an ID that names no point is refused the
same way when its edit comes (nothing is written).

--out writes the hull as `hull` does (.off, .obj, .json, .hull); after a split
or fracture it writes each piece with its number before the extension
(pieces.off: pieces-0.off, the side NX*x+NY*y+NZ*z <= D, and pieces-1.off;
cells-0.off ... for a fracture). --trace writes the run (the first build and
every edit, as stages labelled "add point 40", ...) for render, view and check;
after a split or fracture, each piece's build too, numbered as --out's pieces
(edits.trace: edits-0.trace, edits-1.trace, ...).
Prints one JSON line: points, edits, what they cost (bookkeeping, incremental,
rebuild), vertices, faces, tolerance, ms (the edits' time), pieces.)";

enum class Op { Add, Remove, Move, Merge, Split, Fracture };

struct Edit {
    Op op;
    int line = 0;
    long long id = 0;
    double v[4] = {0, 0, 0, 0};
    std::string file;
    std::uint64_t seed = 0;
};

[[noreturn]] void refuse(const std::string& script, int line, const std::string& why) {
    throw ReadError(script + ":" + std::to_string(line) + ": " + why);
}

// What a merge adds: a hull's vertices (a .hull file, or an OFF or OBJ file, whose vertex list
// read_points takes), or a point file's points ("merging volumes" needs no more than the
// other hull's vertices).
std::vector<Vec3> merge_points(const std::string& path) {
    if (const std::optional<CompactHull> compact = read_if_compact_hull(path)) return to_hull(*compact).positions;
    return read_points(path).points;
}

std::vector<Edit> read_script(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw ReadError("cannot read '" + path + "'");
    std::vector<Edit> edits;
    std::string text;
    int line = 0;
    bool ended = false;
    while (std::getline(in, text)) {
        ++line;
        if (const auto hash = text.find('#'); hash != std::string::npos) text.resize(hash);
        std::istringstream words(text);
        std::vector<std::string> w;
        for (std::string s; words >> s;) w.push_back(s);
        if (w.empty()) continue;
        if (ended) refuse(path, line, "nothing may follow a split or fracture");
        Edit e{};
        e.line = line;
        auto count = [&](std::size_t n, const char* form) {
            if (w.size() != n + 1) refuse(path, line, "'" + w[0] + "' takes " + form + ", not " +
                                                          std::to_string(w.size() - 1) + " words");
        };
        auto real = [&](std::size_t i, const char* what) {
            const auto v = parse_real(w[i]);
            if (!v || !std::isfinite(*v)) refuse(path, line, std::string(what) + " '" + w[i] + "' is not a finite number");
            return *v;
        };
        auto id = [&](std::size_t i) {
            const auto v = parse_whole(w[i]);
            if (!v || *v < 0) refuse(path, line, "the id '" + w[i] + "' is not a point id (a whole number from 0)");
            return static_cast<long long>(*v);
        };
        const std::string& op = w[0];
        if (op == "add") {
            count(3, "X Y Z");
            e.op = Op::Add;
            for (int i = 0; i < 3; ++i) e.v[i] = real(1 + i, "the coordinate");
        } else if (op == "remove") {
            count(1, "ID");
            e.op = Op::Remove;
            e.id = id(1);
        } else if (op == "move") {
            count(4, "ID X Y Z");
            e.op = Op::Move;
            e.id = id(1);
            for (int i = 0; i < 3; ++i) e.v[i] = real(2 + i, "the coordinate");
        } else if (op == "merge") {
            count(1, "FILE");
            e.op = Op::Merge;
            e.file = (std::filesystem::path(path).parent_path() / w[1]).string();  // relative to the script
        } else if (op == "split") {
            count(4, "NX NY NZ D");
            e.op = Op::Split;
            for (int i = 0; i < 4; ++i) e.v[i] = real(1 + i, "the plane's number");
            if (e.v[0] == 0 && e.v[1] == 0 && e.v[2] == 0) refuse(path, line, "the plane's normal is zero");
            ended = true;
        } else if (op == "fracture") {
            count(2, "N SEED");
            e.op = Op::Fracture;
            const auto n = parse_whole(w[1]);
            if (!n || *n < 1 || *n > 1000) refuse(path, line, "the cell count '" + w[1] + "' is not a whole number from 1 to 1000");
            e.id = *n;
            const auto s = parse_unsigned(w[2]);
            if (!s) refuse(path, line, "the seed '" + w[2] + "' is not a whole number from 0 to 2^64-1");
            e.seed = *s;
            ended = true;
        } else {
            refuse(path, line, "unknown edit '" + op + "' (add, remove, move, merge, split, fracture)");
        }
        edits.push_back(std::move(e));
    }
    if (in.bad()) throw ReadError("cannot read '" + path + "'");
    return edits;
}

}  // namespace

struct EditCommand::Options {
    std::string input, script, out, trace;
    BuildSettings build;
};

EditCommand::EditCommand(CLI::App& app) : o_(std::make_unique<Options>()) {
    sub_ = app.add_subcommand("edit", "Edit a hull in place: add, remove, move, merge, split, fracture");
    sub_->footer(std::string(kEditDetail) + "\n\n" + kExitCodesHelp);
    Options& o = *o_;
    sub_->add_option("POINTS", o.input, "point file or trace, or - for standard input")->required();
    sub_->add_option("--script", o.script, "the edits, one a line")->required()->option_text("FILE");
    add_eps_option(sub_, o.build.eps, "distance below which a point counts as on a plane, kept\n"
                                      "for every edit; 0 (the default) derives it from POINTS");
    sub_->add_option("--out", o.out, "the hull (.off, .obj, .json, .hull); pieces get -0, -1, ...")
        ->option_text("PATH");
    sub_->add_option("--trace", o.trace, "the run as a trace, for render, view and check")->option_text("PATH");
}

EditCommand::~EditCommand() = default;

int EditCommand::run() const {
    const Options& o = *o_;
    if (!o.out.empty() && !hull_file_extension_known(o.out))
        return usage_error("edit", "--out: the extension must be .off, .obj, .json or .hull");
    const BuildInput in = build_input(read_run_input(o.input), o.build);
    const std::vector<Edit> edits = read_script(o.script);
    std::vector<std::vector<Vec3>> merged(edits.size());
    for (std::size_t i = 0; i < edits.size(); ++i)
        if (edits[i].op == Op::Merge) {
            try {
                merged[i] = merge_points(edits[i].file);
            } catch (const ReadError& e) {
                refuse(o.script, edits[i].line, e.what());
            }
        }

    HullOptions options = in.options;
    options.max_vertices = 0;
    if (options.tolerance <= 0 && !in.points.empty()) options.tolerance = derived_tolerance(in.points);
    std::optional<TraceWriter> writer;
    try {
        if (!o.trace.empty()) writer.emplace(o.trace, in.points, in.dimension, options);
    } catch (const WriteError& e) {
        std::cerr << "hullscope edit: " << e.what() << '\n';
        return kFailed;
    }
    EditableHull hull(in.points, options, writer ? &*writer : nullptr);
    int counts[4] = {0, 0, 0, 0};
    std::vector<std::vector<Vec3>> pieces;
    const auto t0 = std::chrono::steady_clock::now();
    for (std::size_t i = 0; i < edits.size(); ++i) {
        const Edit& e = edits[i];
        const Vec3 p{e.v[0], e.v[1], e.v[2]};
        auto known = [&] {
            if (e.id > INT32_MAX || !hull.contains(static_cast<int>(e.id)))
                refuse(o.script, e.line, "there is no point " + std::to_string(e.id) + " (ids run from 0 to " +
                                             std::to_string(hull.id_count() - 1) + "; a removed or moved point's id is gone)");
        };
        switch (e.op) {
            case Op::Add: hull.add(p); break;
            case Op::Remove: known(); hull.remove(static_cast<int>(e.id)); break;
            case Op::Move: known(); hull.move(static_cast<int>(e.id), p); break;
            case Op::Merge: hull.merge(merged[i]); break;
            case Op::Split: {
                auto two = hull.split_points(p, e.v[3]);
                for (auto& side : two) pieces.push_back(std::move(side));
                continue;
            }
            case Op::Fracture: pieces = hull.fracture_points(static_cast<int>(e.id), e.seed); continue;
        }
        ++counts[static_cast<int>(hull.last_work())];
    }
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    hull.finish_narration();
    const Hull result = hull.hull();
    nlohmann::ordered_json line = {{"points", hull.point_count()},
                                   {"edits", edits.size()},
                                   {edit_work_name(EditWork::Bookkeeping), counts[static_cast<int>(EditWork::Bookkeeping)]},
                                   {edit_work_name(EditWork::Incremental), counts[static_cast<int>(EditWork::Incremental)]},
                                   {edit_work_name(EditWork::Rebuild), counts[static_cast<int>(EditWork::Rebuild)]},
                                   {"vertices", result.vertices.size()},
                                   {"faces", result.faces.size()},
                                   {"tolerance", result.tolerance},
                                   {"ms", ms},
                                   {"status", hull_status_name(result.status)}};
    std::vector<Hull> piece_hulls;
    try {
        if (writer) {  // the edits' trace first: a piece's failed trace leaves it whole
            line["trace"] = o.trace;
            line["events"] = writer->events();
            writer->finish();
        }
        if (!pieces.empty()) {
            // Each piece is a hull of its own, built (and with --trace narrated, in a trace of
            // its own numbered as --out's pieces) with the edited hull's tolerance.
            nlohmann::ordered_json list = nlohmann::ordered_json::array();
            HullOptions piece_options;
            piece_options.tolerance = hull.tolerance();
            for (std::size_t i = 0; i < pieces.size(); ++i) {
                const std::vector<Vec3>& points = pieces[i];
                std::optional<TraceWriter> piece_trace;
                const std::string trace_path = numbered(o.trace, i, 0);
                if (writer && !points.empty()) piece_trace.emplace(trace_path, points, 3, piece_options);
                Hull h;
                if (!points.empty()) h = QuickHull3D().build(points, piece_options, piece_trace ? &*piece_trace : nullptr);
                else h.status = HullStatus::TooFewPoints;
                nlohmann::ordered_json piece = {{"points", points.size()}, {"vertices", h.vertices.size()},
                                                {"faces", h.faces.size()}};
                if (piece_trace) {
                    piece["trace"] = trace_path;
                    piece_trace->finish();
                }
                list.push_back(piece);
                piece_hulls.push_back(std::move(h));
            }
            line["pieces"] = list;
        }
        if (!o.out.empty()) {
            if (piece_hulls.empty()) write_hull_file(o.out, result);
            for (std::size_t i = 0; i < piece_hulls.size(); ++i)
                if (piece_hulls[i].status == HullStatus::Ok) write_hull_file(numbered(o.out, i, 0), piece_hulls[i]);
        }
    } catch (const WriteError& e) {
        std::cerr << "hullscope edit: " << e.what() << '\n';
        return kFailed;
    }
    std::cout << line.dump() << std::endl;
    if (result.status != HullStatus::Ok) {
        std::cerr << "hullscope edit: the points have no hull (" << hull_status_name(result.status) << ")\n";
        return kNoHull;
    }
    return kDone;
}

}  // namespace hullscope::cli
