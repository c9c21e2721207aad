// Files written whole or not at all, and standard output checked.
//
// Every file hullscope writes goes through OutputFile: the bytes go to a temporary file beside
// the target, which takes the target's name only once everything was written, flushed and
// synced (commit). A write that fails, or an OutputFile destroyed without commit (an exception,
// an early return), removes the temporary, so no partial file is ever left under the name asked
// for and an earlier file of that name survives. Where the target is not a regular file
// (/dev/stdout, a pipe, /dev/full), nothing can be renamed into place and the bytes go straight
// to it, every error still reported.
#pragma once

#include <cstdio>
#include <memory>
#include <ostream>
#include <stdexcept>
#include <string>
#include <string_view>

namespace hullscope {

// "cannot write 'PATH': <the system's reason>".
class WriteError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// Synced: commit() syncs the file to disk before the rename, so a crash leaves the old file or
// the new one. Scratch: a file another process reads at once and nobody keeps (the candidates
// `reduce` hands to a command) is renamed into place whole but not synced, which costs more
// than the rest of such a run.
enum class Durability { Synced, Scratch };

class OutputFile {
public:
    // Checks the target (a directory, a read-only file, a missing folder: refused now, with the
    // reason) and opens the temporary. Throws WriteError.
    explicit OutputFile(std::string path, Durability durability = Durability::Synced);
    ~OutputFile();
    OutputFile(const OutputFile&) = delete;
    OutputFile& operator=(const OutputFile&) = delete;

    const std::string& path() const { return path_; }
    // The open file, for writers that take a FILE* (libpng, buffered writers).
    std::FILE* stream() const { return file_; }
    // The same file as a std::ostream, for writers that take one.
    std::ostream& out();
    void write(std::string_view bytes);

    // Flushes, syncs, closes and renames into place. Throws WriteError naming the first failure
    // since the file was opened; the temporary is gone either way.
    void commit();

private:
    void discard() noexcept;
    [[noreturn]] void fail(int error);

    std::string path_;       // the name asked for
    Durability durability_;
    std::string target_;     // path_, or the file it links to
    std::string temporary_;  // empty when writing straight to path_
    std::FILE* file_ = nullptr;
    struct Stream;
    std::unique_ptr<Stream> stream_;
};

// The sentence for a failed write: "cannot write 'PATH': No space left on device".
std::string write_error_message(const std::string& path, int error);

// Gives std::cout a buffer of its own over descriptor 1 that remembers why a write failed
// (called once, first thing in main).
void capture_stdout();
// Flushes standard output (std::cout and the C stream) and says whether everything written to
// it arrived: empty when it did, else "cannot write standard output: <reason>".
std::string finish_stdout();

}  // namespace hullscope
