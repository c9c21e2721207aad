#include "run_loader.hpp"

#include <chrono>
#include <filesystem>
#include <iostream>
#include <iterator>

#include "hullscope/point_io.hpp"
#include "hullscope/text.hpp"
#include "hullscope/trace_io.hpp"
#include "hullscope/validate.hpp"

namespace hullscope::ui {

namespace {


// Points settled so far (discarded as interior, or taken as EP) over all points: how far the
// build has come, near enough for a progress bar.
class ProgressListener final : public HullListener {
public:
    explicit ProgressListener(std::atomic<float>& progress) : progress_(progress) {}
    void expect(std::size_t points) { n_ = points; }
    void on_event(const Event& e) override {
        // Points made interior or vertices are settled: none comes back.
        if (const auto* m = std::get_if<PointsMovedEvent>(&e);
            m && (m->status == PointStatus::Interior || m->status == PointStatus::Vertex))
            settled_ += m->points.size();
        else return;
        if (n_ > 0) progress_ = std::min(1.0f, static_cast<float>(settled_) / static_cast<float>(n_));
    }

private:
    std::atomic<float>& progress_;
    std::size_t n_ = 0, settled_ = 0;
};

}  // namespace

std::optional<RunRequest> lecture_request(std::string_view name) {
    const std::optional<gen::LectureInput> lecture = gen::lecture_input(name);
    if (!lecture) return std::nullopt;
    RunRequest r;
    r.source = RunRequest::Source::Points;
    r.points = lecture->points;
    r.dimension = lecture->dimension;
    r.label = std::string(lecture->title);
    r.from_start = true;
    return r;
}

std::string RunRequest::name() const {
    switch (source) {
        case Source::Demo: return "demo";
        case Source::Points: return label;
        case Source::File: return path == "-" ? std::string("standard input") : std::filesystem::path(path).filename().string();
        case Source::Generator: {
            std::string s = "gen " + kind;
            if (kind == "lattice") {
                s += " k=" + std::to_string(params.k > 0 ? params.k : gen::lattice_side(params.n));
            } else if (kind == "cylinder") {
                int rings = params.rings, per_ring = params.per_ring;
                gen::cylinder_shape(params.n, rings, per_ring);
                s += " rings=" + std::to_string(rings) + " per_ring=" + std::to_string(per_ring);
            } else {
                s += " n=" + std::to_string(params.n);
            }
            if (kind != "lattice" && kind != "cylinder") s += " seed=" + std::to_string(params.seed);
            if (kind == "shell") s += " width=" + number_text(params.width, 6);
            if (kind == "clusters") s += " spread=" + number_text(params.spread, 6) + " centres=" + std::to_string(params.centres);
            if (kind == "far") s += " offset=" + number_text(params.offset, 6);
            return s;
        }
    }
    return "";
}

RunLoader::~RunLoader() {
    // A build cannot be stopped halfway; the one under way finishes, the waiting one is dropped.
    {
        std::lock_guard lock(mutex_);
        waiting_.reset();
    }
    if (thread_.joinable()) thread_.join();
}

void RunLoader::start(RunRequest request) {
    std::lock_guard lock(mutex_);
    if (busy_) {
        waiting_ = std::move(request);
        return;
    }
    if (thread_.joinable()) thread_.join();
    busy_ = true;
    thread_ = std::thread([this, r = std::move(request)]() mutable { work(std::move(r)); });
}

bool RunLoader::busy() const { return busy_; }
float RunLoader::progress() const { return progress_; }

std::string RunLoader::stage() const {
    std::lock_guard lock(mutex_);
    return stage_;
}

std::optional<LoadedRun> RunLoader::take() {
    std::lock_guard lock(mutex_);
    std::optional<LoadedRun> out = std::move(done_);
    done_.reset();
    return out;
}

void RunLoader::work(RunRequest request) {
    for (;;) {
        auto set_stage = [&](const char* s, float p) {
            std::lock_guard lock(mutex_);
            stage_ = s;
            progress_ = p;
        };
        const auto t0 = std::chrono::steady_clock::now();
        LoadedRun out;
        out.request = request;
        try {
            set_stage("reading", -1);
            HullOptions options;
            options.tolerance = request.tolerance;
            options.max_vertices = request.max_vertices;
            ProgressListener progress(progress_);
            auto building = [&](std::size_t points) {
                set_stage("building", 0);
                progress.expect(points);
            };
            auto build = [&](std::vector<Vec3> points, int dimension, std::string source) {
                building(points.size());
                return build_run(std::move(points), dimension, std::move(source), options, &progress);
            };
            Run run;
            if (request.source == RunRequest::Source::Demo) {
                run = build(gen::demo_points(), 3, "demo");
            } else if (request.source == RunRequest::Source::Points) {
                run = build(request.points, request.dimension, request.label);
            } else if (request.source == RunRequest::Source::Generator) {
                const gen::Kind* kind = gen::find_kind(request.kind);
                if (!kind) throw std::runtime_error("unknown generator '" + request.kind + "'");
                gen::Params p = request.params;
                if (request.kind == "lattice" && p.k <= 0) p.k = gen::lattice_side(p.n);
                if (request.kind == "cylinder") gen::cylinder_shape(p.n, p.rings, p.per_ring);
                const long long count = request.kind == "lattice"    ? static_cast<long long>(p.k) * p.k * p.k
                                        : request.kind == "cylinder" ? static_cast<long long>(p.rings) * p.per_ring
                                                                     : static_cast<long long>(p.n);
                if (count > kMaxGeneratedPoints)
                    throw std::runtime_error(request.name() + ": " + std::to_string(count) +
                                             " points, more than the viewer's 10^7");
                run = build(kind->make(p), kind->dimension, request.name());
            } else {
                // A trace is shown as recorded, or its points built again (rebuild). Standard
                // input is read once and kept, for re-runs.
                if (request.path == "-" && !stdin_data_)
                    stdin_data_.emplace(std::istreambuf_iterator<char>(std::cin), std::istreambuf_iterator<char>());
                OpenOptions open;
                open.hull = options;
                open.rebuild = request.rebuild;
                open.also = &progress;
                open.stdin_data = stdin_data_ ? &*stdin_data_ : nullptr;
                open.before_build = building;
                run = open_run(request.path, open);
            }
            set_stage("indexing", -1);
            out.options = run.options;
            out.from_trace = run.from_trace;
            if (run.from_stream) out.program = run.writer_version.substr(0, run.writer_version.find(' '));
            out.replay = std::make_unique<Replay>(std::move(run));
        } catch (const std::bad_alloc&) {
            out.error = "out of memory";
        } catch (const std::exception& e) {
            out.error = e.what();
        }
        out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        std::lock_guard lock(mutex_);
        done_ = std::move(out);  // a newer request supersedes an untaken one
        stage_.clear();
        progress_ = -1;
        if (!waiting_) {
            busy_ = false;
            return;
        }
        request = std::move(*waiting_);
        waiting_.reset();
    }
}

RunChecker::~RunChecker() { stop(); }

void RunChecker::stop() {
    cancel_ = true;
    if (thread_.joinable()) thread_.join();
    cancel_ = false;
}

void RunChecker::start(std::vector<Vec3> points, HullOptions options) {
    stop();
    {
        std::lock_guard lock(mutex_);
        result_.reset();
        detail_.clear();
        finding_.reset();
    }
    busy_ = true;
    progress_ = 0;
    checked_ = -1;
    thread_ = std::thread([this, pts = std::move(points), options] {
        const double n = static_cast<double>(std::max<std::size_t>(1, pts.size()));
        const StepwiseCheck check = check_build(pts, options, [&](int iteration) {
            checked_ = iteration;
            progress_ = std::min(0.99f, static_cast<float>(iteration / n));
            return !cancel_;
        });
        std::string detail;
        if (!check.issues.empty()) detail = check.issues.front().invariant + ": " + check.issues.front().detail;
        std::lock_guard lock(mutex_);
        if (!check.cancelled && !cancel_) {
            result_ = check.broken_iteration, detail_ = detail;
            if (!check.issues.empty()) finding_ = check.issues.front();
        }
        progress_ = 1;
        busy_ = false;
    });
}

std::optional<int> RunChecker::result(std::string* detail) const {
    std::lock_guard lock(mutex_);
    if (detail) *detail = detail_;
    return result_;
}

std::optional<ValidationIssue> RunChecker::finding() const {
    std::lock_guard lock(mutex_);
    return busy_ ? std::nullopt : finding_;
}

std::size_t step_after_iteration(const Replay& replay, int iteration) {
    // The step before the next iteration's stage event (or before the finish).
    const EventLog::Events events = replay.events();
    for (std::size_t i = 0; i < events.size(); ++i) {
        if (const auto* st = std::get_if<StageEvent>(&events[i]);
            st && (st->kind == StageKind::Finish || (st->kind == StageKind::Iteration && st->number > iteration)))
            return i;
        if (std::holds_alternative<DoneEvent>(events[i])) return i;
    }
    return replay.step_count() - 1;
}

}  // namespace hullscope::ui
