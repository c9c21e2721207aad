#include "hullscope/reduce/command_predicate.hpp"

#include <cerrno>
#include <algorithm>
#include <chrono>
#include <cstdint>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <thread>
#include <utility>
#include <vector>

#include <fcntl.h>
#include <poll.h>
#include <spawn.h>
#include <sys/syscall.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include "hullscope/reduce/reduce.hpp"

extern char** environ;

namespace hullscope::reduce {

namespace {

const char* extension(PointWriteFormat format) {
    switch (format) {
        case PointWriteFormat::Qhull: return ".txt";
        case PointWriteFormat::Off: return ".off";
        case PointWriteFormat::Obj: return ".obj";
        case PointWriteFormat::Ply: return ".ply";
    }
    return ".txt";
}

std::string shell_quoted(const std::string& s) {
    std::string out = "'";
    for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return out + "'";
}

// posix_spawn's attributes and file actions, released however the spawn ends.
struct SpawnSetup {
    posix_spawnattr_t attr;
    posix_spawn_file_actions_t actions;
    SpawnSetup() {
        posix_spawnattr_init(&attr);
        posix_spawn_file_actions_init(&actions);
    }
    ~SpawnSetup() {
        posix_spawn_file_actions_destroy(&actions);
        posix_spawnattr_destroy(&attr);
    }
    SpawnSetup(const SpawnSetup&) = delete;
    SpawnSetup& operator=(const SpawnSetup&) = delete;
};

// Exited (or killed) without being reaped yet, so that its pid, the group's id, stays taken.
bool has_ended(pid_t pid) {
    siginfo_t info{};
    if (waitid(P_PID, static_cast<id_t>(pid), &info, WEXITED | WNOHANG | WNOWAIT) != 0) return errno != EINTR;
    return info.si_pid == pid;
}

// How often a run looks at the interrupt flag.
constexpr std::chrono::microseconds kInterruptPoll{50000};

// Waits for a process to end, woken the moment it does through a pidfd (Linux 5.3), else by
// polling at growing intervals.
class ProcessWatch {
public:
    explicit ProcessWatch(pid_t pid) : fd_(static_cast<int>(syscall(SYS_pidfd_open, pid, 0))) {}
    ~ProcessWatch() {
        if (fd_ >= 0) close(fd_);
    }
    ProcessWatch(const ProcessWatch&) = delete;
    ProcessWatch& operator=(const ProcessWatch&) = delete;

    // Returns when the process has ended or after at most `limit`.
    void wait(std::chrono::microseconds limit) {
        if (fd_ >= 0) {
            pollfd p{fd_, POLLIN, 0};
            poll(&p, 1, static_cast<int>(std::max<std::int64_t>(1, (limit.count() + 999) / 1000)));
            return;
        }
        std::this_thread::sleep_for(std::min(pause_, limit));
        pause_ = std::min(pause_ * 2, std::chrono::microseconds(10000));
    }

private:
    int fd_;
    std::chrono::microseconds pause_{50};
};

int reap(pid_t pid) {
    int status = 0;
    while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    return status;
}

}  // namespace

std::string CommandRun::describe() const {
    if (timed_out) return "timed out (killed, with its process group)";
    if (signal != 0) {
        const char* name = strsignal(signal);
        return "killed by signal " + std::to_string(signal) + (name ? std::string(" (") + name + ")" : "");
    }
    return "exit status " + std::to_string(exit_status);
}

std::string substitute_path(const std::string& command, const std::string& path) {
    const std::string quoted = shell_quoted(path);
    std::string out;
    for (std::size_t i = 0; i < command.size(); ++i) {
        if (command.compare(i, 2, "{}") == 0) {
            out += quoted;
            ++i;
        } else {
            out += command[i];
        }
    }
    return out;
}

CommandFails::CommandFails(CommandOptions options) : options_(std::move(options)) {
    const char* tmp = std::getenv("TMPDIR");
    std::string pattern = std::string(tmp && *tmp ? tmp : "/tmp") + "/hullscope-reduce-XXXXXX";
    std::vector<char> buf(pattern.begin(), pattern.end());
    buf.push_back('\0');
    if (!mkdtemp(buf.data()))
        throw std::runtime_error("cannot make a folder for the candidates from '" + pattern +
                                 "': " + std::strerror(errno));
    folder_ = buf.data();
    candidate_ = folder_ + "/candidate" + extension(options_.format);
    output_ = folder_ + "/output";
    command_line_ = substitute_path(options_.command, candidate_);
}

CommandFails::~CommandFails() {
    std::error_code ec;
    std::filesystem::remove_all(folder_, ec);
}

bool CommandFails::fails(std::span<const Vec3> points) {
    if (options_.interrupted && options_.interrupted()) throw Interrupted{};
    write_points(candidate_, points, options_.dimension, options_.format, {}, Durability::Scratch);
    last_ = run();
    if (last_.timed_out) ++timeouts_;
    return last_.fails();
}

std::string CommandFails::passing_means() const {
    return "'" + options_.command + "' exits with status 0 on it";
}

std::string CommandFails::output_tail(std::size_t bytes) const {
    std::ifstream in(output_, std::ios::binary);
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    return text.size() > bytes ? text.substr(text.size() - bytes) : text;
}

CommandRun CommandFails::run() {
    SpawnSetup s;
    posix_spawnattr_setpgroup(&s.attr, 0);
    sigset_t defaults, none;
    sigemptyset(&defaults);
    for (int sig : {SIGINT, SIGTERM, SIGQUIT, SIGPIPE, SIGHUP}) sigaddset(&defaults, sig);
    sigemptyset(&none);
    posix_spawnattr_setsigdefault(&s.attr, &defaults);
    posix_spawnattr_setsigmask(&s.attr, &none);
    posix_spawnattr_setflags(&s.attr, POSIX_SPAWN_SETPGROUP | POSIX_SPAWN_SETSIGDEF | POSIX_SPAWN_SETSIGMASK);
    posix_spawn_file_actions_addopen(&s.actions, 0, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_addopen(&s.actions, 1, output_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
    posix_spawn_file_actions_adddup2(&s.actions, 1, 2);

    std::string sh = "sh", dash_c = "-c", line = command_line_;
    char* argv[] = {sh.data(), dash_c.data(), line.data(), nullptr};
    pid_t pid = 0;
    if (const int error = posix_spawn(&pid, "/bin/sh", &s.actions, &s.attr, argv, environ); error != 0)
        throw std::runtime_error(std::string("cannot run /bin/sh: ") + std::strerror(error));

    CommandRun result;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(options_.timeout_s);
    ProcessWatch watch(pid);
    while (!has_ended(pid)) {
        const bool stop = options_.interrupted && options_.interrupted();
        const auto now = std::chrono::steady_clock::now();
        if (stop || now >= deadline) {
            kill(-pid, SIGKILL);
            reap(pid);
            if (stop) throw Interrupted{};
            result.timed_out = true;
            return result;
        }
        watch.wait(std::min(std::chrono::duration_cast<std::chrono::microseconds>(deadline - now), kInterruptPoll));
    }
    kill(-pid, SIGKILL);  // what it left running in its group; the group id is still its own
    const int status = reap(pid);
    if (WIFEXITED(status)) result.exit_status = WEXITSTATUS(status);
    if (WIFSIGNALED(status)) result.signal = WTERMSIG(status);
    return result;
}

}  // namespace hullscope::reduce
