// The progress of `hullscope reduce` on standard error: a bar redrawn in place when standard
// error is a terminal, else a plain line every few seconds (a log stays readable).
#pragma once

#include <chrono>
#include <cstdio>
#include <string>

#include <unistd.h>

#include "hullscope/reduce/reduce.hpp"

namespace hullscope::cli {

class ReduceProgress {
public:
    explicit ReduceProgress(std::size_t points_before)
        : points_before_(points_before), terminal_(isatty(STDERR_FILENO) == 1), start_(Clock::now()),
          last_(start_) {}
    ~ReduceProgress() { finish(); }
    ReduceProgress(const ReduceProgress&) = delete;
    ReduceProgress& operator=(const ReduceProgress&) = delete;

    void update(const reduce::Progress& p) {
        const auto now = Clock::now();
        if (now - last_ < (terminal_ ? std::chrono::milliseconds(100) : std::chrono::milliseconds(5000))) return;
        last_ = now;
        const double seconds = std::chrono::duration<double>(now - start_).count();
        char counts[160];
        std::snprintf(counts, sizeof counts, "round %d, %s stage: %zu of %zu points, %zu runs, %.1f s", p.round,
                      reduce::stage_name(p.stage), p.points, points_before_, p.runs, seconds);
        if (!terminal_) {
            std::fprintf(stderr, "hullscope reduce: %s\n", counts);
            return;
        }
        // The bar: this pass of the stage (ddmin's tests at one granularity, the coordinates).
        constexpr int kWidth = 24;
        const int filled = p.steps ? static_cast<int>(kWidth * std::min(p.step, p.steps) / p.steps) : 0;
        std::string bar = std::string(static_cast<std::size_t>(filled), '#') +
                          std::string(static_cast<std::size_t>(kWidth - filled), '.');
        std::fprintf(stderr, "\r\033[Kreduce [%s] %s", bar.c_str(), counts);
        std::fflush(stderr);
        drawn_ = true;
    }

    // Clears the bar, so that what follows starts on a clean line.
    void finish() {
        if (drawn_) std::fputs("\r\033[K", stderr);
        drawn_ = false;
    }

private:
    using Clock = std::chrono::steady_clock;
    std::size_t points_before_;
    bool terminal_;
    Clock::time_point start_, last_;
    bool drawn_ = false;
};

}  // namespace hullscope::cli
