// `hullscope gen KIND`: the generators of src/gen as files in the qhull/rbox format, so that a
// demonstration or a bug report can name its input by a command line instead of attaching it.
#include "gen_command.hpp"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <limits>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include <CLI/CLI.hpp>

#include "hullscope/catalogue.hpp"
#include "hullscope/output_file.hpp"
#include "hullscope/point_writer.hpp"

#include "cli_checks.hpp"
#include "exit_codes.hpp"

namespace hullscope::cli {

namespace {


constexpr long long kMaxPoints = 100'000'000;  // 2.4 GB of points in memory, a few GB of text

using gen::Kind;
using gen::Params;
using gen::find_kind;
using gen::kinds;


// Buffered output: numbers formatted by std::to_chars into a block, written a block at a time.
class Writer {
public:
    explicit Writer(std::FILE* file) : file_(file), buf_(1 << 20) {}

    void text(std::string_view s) {
        reserve(s.size());
        std::memcpy(buf_.data() + used_, s.data(), s.size());
        used_ += s.size();
    }
    void number(double v) {  // as printf's %.17g: round-trips every double
        reserve(32);
        auto r = std::to_chars(buf_.data() + used_, buf_.data() + buf_.size(), v,
                               std::chars_format::general, 17);
        used_ = static_cast<std::size_t>(r.ptr - buf_.data());
    }
    void put(char c) {
        reserve(1);
        buf_[used_++] = c;
    }
    // False, with errno kept in error(), once any write has failed.
    bool flush() {
        if (ok_ && used_ > 0 && std::fwrite(buf_.data(), 1, used_, file_) != used_) fail();
        used_ = 0;
        if (ok_ && std::fflush(file_) != 0) fail();
        return ok_;
    }
    int error() const { return error_; }

private:
    void reserve(std::size_t bytes) {
        if (used_ + bytes <= buf_.size()) return;
        if (ok_ && std::fwrite(buf_.data(), 1, used_, file_) != used_) fail();
        used_ = 0;
        if (bytes > buf_.size()) buf_.resize(bytes);
    }
    void fail() {
        ok_ = false;
        error_ = errno;
    }

    std::FILE* file_;
    std::vector<char> buf_;
    std::size_t used_ = 0;
    bool ok_ = true;
    int error_ = 0;
};

void write_points(Writer& w, const std::string& header, const std::vector<Vec3>& points, int dim) {
    w.text(header);
    w.put('\n');
    w.text(std::to_string(points.size()));
    w.put('\n');
    for (const Vec3& p : points) {
        w.number(p.x);
        w.put(' ');
        w.number(p.y);
        if (dim == 3) {
            w.put(' ');
            w.number(p.z);
        }
        w.put('\n');
    }
}

int usage(const std::string& message) { return usage_error("gen", message); }

int cannot_write(const std::string& name, int err) {
    std::cerr << "hullscope gen: cannot write " << name << ": "
              << (err ? std::strerror(err) : "write error") << '\n';
    return kFailed;
}

constexpr const char* kGenDetail = R"(Writes KIND's points in the qhull/rbox format that `hullscope hull` and qhull
read: the dimension followed by the command that makes the same file (as rbox
does, e.g. "3 hullscope gen ball --n 1000 --seed 7"), the point count, then one
point a line, each coordinate printed as %.17g so that it reads back exactly.
The same arguments give the same file, byte for byte. `hullscope gen --list`
names the kinds; --k, --rings, --per-ring, --width, --spread, --centres and
--offset belong to one kind each.)";

}  // namespace

struct GenCommand::Options {
    std::string kind;
    bool list = false;
    std::string n, seed, out, k, rings, per_ring, width, spread, centres, offset;
    CLI::Option *n_opt, *seed_opt, *k_opt, *rings_opt, *per_ring_opt, *width_opt, *spread_opt,
        *centres_opt, *offset_opt;
};

GenCommand::GenCommand(CLI::App& app) : o_(std::make_unique<Options>()) {
    sub_ = app.add_subcommand("gen", "Write a reproducible point set (cube, ball, sphere, ...; see --list)");
    sub_->footer(std::string(kGenDetail) + "\n\n" + kExitCodesHelp);
    Options& o = *o_;
    sub_->add_option("KIND", o.kind, "what to make; --list names the kinds");
    sub_->add_flag("--list", o.list, "print each kind with a line saying what it makes");
    o.n_opt = sub_->add_option("-n,--n", o.n, "number of points (default 1000, at most 10^8)")
                  ->option_text("N");
    o.seed_opt = sub_->add_option("--seed", o.seed, "seed of the generator, 0 to 2^64-1 (default 1)")
                     ->option_text("S");
    sub_->add_option("--out", o.out, "write to FILE (default: standard output, also -)")->option_text("FILE");
    o.k_opt = sub_->add_option("--k", o.k, "lattice: k points a side (default round(cbrt(n)))")
                  ->option_text("K");
    o.rings_opt = sub_->add_option("--rings", o.rings, "cylinder: number of rings")->option_text("R");
    o.per_ring_opt =
        sub_->add_option("--per-ring", o.per_ring, "cylinder: points on each ring")->option_text("P");
    o.width_opt = sub_->add_option("--width", o.width, "shell: radial width, in [0, 2] (default 1e-3)")
                      ->option_text("W");
    o.spread_opt =
        sub_->add_option("--spread", o.spread,
                         "clusters: relative distance of near-duplicates,\nin [0, 1] (default 1e-13)")
            ->option_text("X");
    o.centres_opt =
        sub_->add_option("--centres", o.centres, "clusters: number of centres (default 32)")
            ->option_text("C");
    o.offset_opt = sub_->add_option("--offset", o.offset, "far: the centre's coordinates (default 1e6)")
                       ->option_text("D");
}

GenCommand::~GenCommand() = default;

int GenCommand::run() const {
    const Options& o = *o_;
    if (o.list) {
        for (const Kind& k : kinds()) {
            std::string name = k.name;
            name.resize(std::max<std::size_t>(name.size() + 2, 15), ' ');
            std::cout << name << k.what << '\n';
        }
        std::cout.flush();
        return kDone;
    }
    if (o.kind.empty()) return usage("KIND is missing (hullscope gen --list names the kinds)");
    const Kind* kind = find_kind(o.kind);
    if (!kind)
        return usage("unknown kind '" + o.kind + "' (hullscope gen --list names the kinds)");
    const std::string name = kind->name;

    // Options that belong to one kind only.
    struct Owned {
        const CLI::Option* option;
        const char* owner;
    };
    for (Owned own : {Owned{o.k_opt, "lattice"}, Owned{o.rings_opt, "cylinder"},
                      Owned{o.per_ring_opt, "cylinder"}, Owned{o.width_opt, "shell"},
                      Owned{o.spread_opt, "clusters"}, Owned{o.centres_opt, "clusters"},
                      Owned{o.offset_opt, "far"}}) {
        if (own.option->count() > 0 && name != own.owner)
            return usage(own.option->get_name() + " applies to " + own.owner + " only, not " + name);
    }

    Params p;
    // Checked here, not by CLI11: which options apply depends on KIND.
    auto whole = [&](const std::string& text, const char* option, std::int64_t lo, std::int64_t hi,
                     std::int64_t& out) -> std::string {
        std::string e = check_whole(text, lo, hi, &out);
        return e.empty() ? e : std::string(option) + " " + e;
    };
    auto real = [&](const std::string& text, const char* option, double lo, double hi, double& out) -> std::string {
        std::string e = check_real(text, lo, hi, &out);
        return e.empty() ? e : std::string(option) + " " + e;
    };
    constexpr double kAny = std::numeric_limits<double>::infinity();
    std::int64_t v = 0;
    if (kind->default_n > 0) p.n = kind->default_n;
    if (o.n_opt->count() > 0) {
        if (auto e = whole(o.n, "--n", 1, kMaxPoints, v); !e.empty()) return usage(e);
        p.n = static_cast<std::size_t>(v);
    }
    if (o.seed_opt->count() > 0) {
        if (std::string e = check_seed(o.seed, &p.seed); !e.empty()) return usage("--seed " + e);
    }

    std::string header = std::to_string(kind->dimension) + " hullscope gen " + name;
    if (name == "lattice") {
        if (o.k_opt->count() > 0) {
            if (o.n_opt->count() > 0) return usage("lattice takes --n or --k, not both");
            if (auto e = whole(o.k, "--k", 1, 464, v); !e.empty()) return usage(e + " (464^3 is about 10^8)");
            p.k = static_cast<int>(v);
        } else {
            p.k = gen::lattice_side(p.n);
        }
        header += " --k " + std::to_string(p.k);
    } else if (name == "cylinder") {
        const bool has_rings = o.rings_opt->count() > 0, has_per_ring = o.per_ring_opt->count() > 0;
        if (has_rings && has_per_ring && o.n_opt->count() > 0)
            return usage("cylinder takes --n or both --rings and --per-ring, not all three");
        if (has_rings) {
            if (auto e = whole(o.rings, "--rings", 1, kMaxPoints, v); !e.empty()) return usage(e);
            p.rings = static_cast<int>(v);
        }
        if (has_per_ring) {
            if (auto e = whole(o.per_ring, "--per-ring", 1, kMaxPoints, v); !e.empty()) return usage(e);
            p.per_ring = static_cast<int>(v);
        }
        gen::cylinder_shape(p.n, p.rings, p.per_ring);
        if (static_cast<long long>(p.rings) * p.per_ring > kMaxPoints)
            return usage("cylinder: --rings x --per-ring is " +
                         std::to_string(static_cast<long long>(p.rings) * p.per_ring) +
                         " points, more than 10^8");
        header += " --rings " + std::to_string(p.rings) + " --per-ring " + std::to_string(p.per_ring);
    } else {
        header += " --n " + std::to_string(p.n) + " --seed " + std::to_string(p.seed);
    }
    if (name == "shell") {
        if (o.width_opt->count() > 0)
            if (auto e = real(o.width, "--width", 0, 2, p.width); !e.empty()) return usage(e);
        header += " --width " + shortest_decimal(p.width);
    } else if (name == "clusters") {
        if (o.spread_opt->count() > 0)
            if (auto e = real(o.spread, "--spread", 0, 1, p.spread); !e.empty()) return usage(e);
        if (o.centres_opt->count() > 0) {
            if (auto e = whole(o.centres, "--centres", 1, kMaxPoints, v); !e.empty()) return usage(e);
            p.centres = static_cast<std::size_t>(v);
        }
        header += " --spread " + shortest_decimal(p.spread) + " --centres " + std::to_string(p.centres);
    } else if (name == "far") {
        if (o.offset_opt->count() > 0)
            if (auto e = real(o.offset, "--offset", -kAny, kAny, p.offset); !e.empty()) return usage(e);
        header += " --offset " + shortest_decimal(p.offset);
    }

    const std::vector<Vec3> points = kind->make(p);

    if (o.out.empty() || o.out == "-") {
        Writer w(stdout);
        write_points(w, header, points, kind->dimension);
        if (w.flush()) return kDone;
        std::clearerr(stdout);  // said here, with the reason, not again by main
        return cannot_write("standard output", w.error());
    }
    try {
        OutputFile file(o.out);
        Writer w(file.stream());
        write_points(w, header, points, kind->dimension);
        if (!w.flush()) throw WriteError(write_error_message(o.out, w.error()));
        file.commit();
    } catch (const WriteError& e) {
        std::cerr << "hullscope gen: " << e.what() << '\n';
        return kFailed;
    }
    return kDone;
}

}  // namespace hullscope::cli
