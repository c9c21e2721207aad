#include "input_reducer.hpp"

#include <chrono>
#include <exception>
#include <numeric>
#include <utility>

namespace hullscope::ui {

InputReducer::~InputReducer() { stop(); }

void InputReducer::stop() {
    cancel_ = true;
    if (thread_.joinable()) thread_.join();
    cancel_ = false;
}

void InputReducer::cancel() { cancel_ = true; }

void InputReducer::start(ReduceRequest request) {
    stop();
    {
        std::lock_guard lock(mutex_);
        progress_ = {};
        progress_.points = request.points.size();
        done_.reset();
    }
    busy_ = true;
    thread_ = std::thread([this, r = std::move(request)]() mutable { work(std::move(r)); });
}

reduce::Progress InputReducer::progress() const {
    std::lock_guard lock(mutex_);
    return progress_;
}

std::optional<ReduceOutcome> InputReducer::take() {
    std::lock_guard lock(mutex_);
    return std::exchange(done_, std::nullopt);
}

void InputReducer::work(ReduceRequest request) {
    const auto t0 = std::chrono::steady_clock::now();
    ReduceOutcome out;
    out.input_points = request.points.size();
    const auto interrupted = [this] { return cancel_.load(); };
    try {
        reduce::MadePredicate made =
            reduce::make_predicate(request.predicate, request.options, request.dimension, interrupted);
        reduce::Predicate& predicate = *made.predicate;
        if (request.points.empty() || !predicate.fails(request.points)) {
            out.error = request.points.empty() ? "the run has no points" : "the input does not fail: " + predicate.passing_means();
        } else {
            reduce::Candidate input;
            input.ids.resize(request.points.size());
            std::iota(input.ids.begin(), input.ids.end(), std::size_t(0));
            input.points = std::move(request.points);
            reduce::ReduceOptions options;
            options.dimension = request.dimension;
            options.on_progress = [this](const reduce::Progress& p) {
                std::lock_guard lock(mutex_);
                progress_ = p;
            };
            reduce::ReduceResult result = reduce::reduce(
                std::move(input),
                [&](std::span<const Vec3> points) {
                    if (cancel_) throw reduce::Interrupted{};
                    return predicate.fails(points);
                },
                options);
            out.cancelled = result.interrupted;
            out.runs = result.runs;
            out.smallest = std::move(result.smallest);
            // What it still shows, said on the smallest set itself (not interrupted now).
            if (!out.cancelled && predicate.fails(out.smallest.points)) out.finding = predicate.last_finding();
        }
    } catch (const reduce::Interrupted&) {
        out.cancelled = true;
    } catch (const std::exception& e) {
        out.error = e.what();
    }
    out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::lock_guard lock(mutex_);
    done_ = std::move(out);
    busy_ = false;
}

}  // namespace hullscope::ui
