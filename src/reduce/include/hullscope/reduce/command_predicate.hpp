// A command of the user's as the predicate: each candidate is written to a file and the
// command run on it, so that `reduce` works with anyone's hull code.
#pragma once

#include <cstddef>
#include <functional>
#include <string>

#include "hullscope/point_writer.hpp"
#include "hullscope/reduce/predicate.hpp"

namespace hullscope::reduce {

struct CommandOptions {
    std::string command;  // run by /bin/sh -c, every "{}" replaced by the candidate's path, quoted
    PointWriteFormat format = PointWriteFormat::Qhull;  // of the candidate file
    int dimension = 3;
    double timeout_s = 30;
    std::function<bool()> interrupted;  // polled while the command runs
};

// What one run of the command did.
struct CommandRun {
    int exit_status = 0;     // when it exited
    int signal = 0;          // when a signal killed it (not ours)
    bool timed_out = false;  // killed, with its process group, past the timeout
    bool fails() const { return !timed_out && (signal != 0 || exit_status != 0); }
    bool not_run() const { return signal == 0 && !timed_out && (exit_status == 126 || exit_status == 127); }
    std::string describe() const;  // "exit status 1", "killed by signal 11 (Segmentation fault)", ...
};

// Fails when the command exits with a non-zero status or is killed by a signal (a crash). A run
// past the timeout is killed with its whole process group and counts as passing: the failure
// sought is the command's answer, and a hang is another failure (to seek one, run the command
// under timeout(1), whose exit status 124 then fails). The command runs in a process group of
// its own, standard input from /dev/null, its output kept in a file (output_tail()); whatever
// it leaves running in its group when it ends is killed too. Candidates are written, through
// OutputFile, to candidate.txt (qhull format), .off, .obj or .ply in a folder of their own
// under $TMPDIR (or /tmp), removed with this object.
class CommandFails : public Predicate {
public:
    explicit CommandFails(CommandOptions options);  // throws std::runtime_error: no folder
    ~CommandFails() override;
    CommandFails(const CommandFails&) = delete;
    CommandFails& operator=(const CommandFails&) = delete;

    bool fails(std::span<const Vec3> points) override;
    std::string passing_means() const override;
    std::string last_finding() const override { return last_.describe(); }

    const CommandRun& last_run() const { return last_; }
    std::size_t timeouts() const { return timeouts_; }
    // The end of what the last run printed (standard output and error), at most `bytes`.
    std::string output_tail(std::size_t bytes = 2000) const;
    // The command line as run on the candidate file.
    const std::string& command_line() const { return command_line_; }

private:
    CommandRun run();

    CommandOptions options_;
    std::string folder_, candidate_, output_, command_line_;
    CommandRun last_;
    std::size_t timeouts_ = 0;
};

// `command` with every "{}" replaced by `path`, quoted for the shell.
std::string substitute_path(const std::string& command, const std::string& path);

}  // namespace hullscope::reduce
