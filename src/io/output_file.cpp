#include "hullscope/output_file.hpp"

#include <atomic>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <streambuf>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace hullscope {

namespace {

// A streambuf over the FILE*, so ostream writers and FILE* writers share one buffer and one
// error state.
class StdioBuf : public std::streambuf {
public:
    explicit StdioBuf(std::FILE* f) : f_(f) {}

protected:
    int_type overflow(int_type c) override {
        if (traits_type::eq_int_type(c, traits_type::eof())) return traits_type::not_eof(c);
        return std::fputc(c, f_) == EOF ? traits_type::eof() : c;
    }
    std::streamsize xsputn(const char* s, std::streamsize n) override {
        return static_cast<std::streamsize>(std::fwrite(s, 1, static_cast<std::size_t>(n), f_));
    }
    int sync() override { return std::fflush(f_) == 0 ? 0 : -1; }

private:
    std::FILE* f_;
};

std::string folder_of(const std::string& path) {
    const std::size_t slash = path.find_last_of('/');
    if (slash == std::string::npos) return "";
    return path.substr(0, slash + 1);
}

std::string name_of(const std::string& path) {
    const std::size_t slash = path.find_last_of('/');
    return slash == std::string::npos ? path : path.substr(slash + 1);
}

// Opens a new file that no other process or OutputFile has: "<folder>.<name>.<pid>-<n>.tmp",
// hidden beside the target so the rename stays within one filesystem.
std::FILE* open_temporary(const std::string& path, std::string& temporary) {
    static std::atomic<unsigned> counter{0};
    for (int attempt = 0; attempt < 100; ++attempt) {
        temporary = folder_of(path) + "." + name_of(path) + "." + std::to_string(getpid()) + "-" +
                    std::to_string(counter++) + ".tmp";
        const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
        if (fd >= 0) {
            if (std::FILE* f = ::fdopen(fd, "wb")) return f;
            const int error = errno;
            ::close(fd);
            ::unlink(temporary.c_str());
            errno = error;
            return nullptr;
        }
        if (errno != EEXIST) return nullptr;
    }
    return nullptr;
}

}  // namespace

struct OutputFile::Stream {
    explicit Stream(std::FILE* f) : buf(f), out(&buf) {}
    StdioBuf buf;
    std::ostream out;
};

std::string write_error_message(const std::string& path, int error) {
    return "cannot write '" + path + "': " + (error ? std::strerror(error) : "write error");
}

OutputFile::OutputFile(std::string path, Durability durability) : path_(std::move(path)), durability_(durability) {
    if (path_.empty()) throw WriteError("cannot write a file with an empty name");
    struct stat st {};
    // stat follows a symbolic link: the file it names is the one replaced, the link stays.
    const bool exists = ::stat(path_.c_str(), &st) == 0;
    if (exists && S_ISDIR(st.st_mode)) throw WriteError(write_error_message(path_, EISDIR));
    // A read-only file is refused as opening it would be, not replaced behind its owner's back.
    if (exists && ::access(path_.c_str(), W_OK) != 0) throw WriteError(write_error_message(path_, errno));
    if (exists && !S_ISREG(st.st_mode)) {
        file_ = std::fopen(path_.c_str(), "wb");
        if (!file_) throw WriteError(write_error_message(path_, errno));
        return;
    }
    std::string target = path_;
    if (exists) {
        // Write beside the real file when the path is a link, so the link keeps pointing at it.
        if (char* resolved = ::realpath(path_.c_str(), nullptr)) {
            target = resolved;
            std::free(resolved);
        }
    }
    file_ = open_temporary(target, temporary_);
    if (!file_) {
        const int error = errno;
        temporary_.clear();
        throw WriteError(write_error_message(path_, error));
    }
    target_ = target;
}

OutputFile::~OutputFile() { discard(); }

std::ostream& OutputFile::out() {
    if (!stream_) stream_ = std::make_unique<Stream>(file_);
    return stream_->out;
}

void OutputFile::write(std::string_view bytes) {
    if (!bytes.empty()) std::fwrite(bytes.data(), 1, bytes.size(), file_);
}

void OutputFile::discard() noexcept {
    if (file_) std::fclose(file_);
    file_ = nullptr;
    if (!temporary_.empty()) ::unlink(temporary_.c_str());
    temporary_.clear();
}

void OutputFile::fail(int error) {
    discard();
    throw WriteError(write_error_message(path_, error));
}

void OutputFile::commit() {
    if (!file_) throw WriteError(write_error_message(path_, 0));
    if (stream_) stream_->out.flush();
    // ferror: some earlier write failed (its errno may since have changed; flush tries again).
    if (std::fflush(file_) != 0 || std::ferror(file_)) fail(errno);
    if (!temporary_.empty() && durability_ == Durability::Synced && ::fsync(::fileno(file_)) != 0 &&
        errno != EINVAL)
        fail(errno);
    std::FILE* f = file_;
    file_ = nullptr;
    if (std::fclose(f) != 0) {
        const int error = errno;
        discard();
        throw WriteError(write_error_message(path_, error));
    }
    if (temporary_.empty()) return;
    if (::rename(temporary_.c_str(), target_.c_str()) != 0) {
        const int error = errno;
        discard();
        throw WriteError(write_error_message(path_, error));
    }
    temporary_.clear();
}

namespace {

// std::cout's buffer: writes to descriptor 1 and keeps the first error's errno, which a later
// flush no longer knows (a FILE* only remembers that something failed).
class StdoutBuf : public std::streambuf {
public:
    StdoutBuf() { setp(buf_, buf_ + sizeof buf_); }
    int error() const { return error_; }
    bool failed() const { return failed_; }

protected:
    int_type overflow(int_type c) override {
        if (!drain()) return traits_type::eof();
        if (!traits_type::eq_int_type(c, traits_type::eof())) {
            *pptr() = traits_type::to_char_type(c);
            pbump(1);
        }
        return traits_type::not_eof(c);
    }
    int sync() override { return drain() ? 0 : -1; }

private:
    bool drain() {
        const char* p = pbase();
        while (p < pptr() && !failed_) {
            const ssize_t n = ::write(STDOUT_FILENO, p, static_cast<std::size_t>(pptr() - p));
            if (n < 0 && errno == EINTR) continue;
            if (n <= 0) {
                failed_ = true;
                error_ = n < 0 ? errno : 0;
                break;
            }
            p += n;
        }
        setp(buf_, buf_ + sizeof buf_);  // what could not be written is dropped, the error kept
        return !failed_;
    }

    char buf_[1 << 16];
    bool failed_ = false;
    int error_ = 0;
};

StdoutBuf* stdout_buf = nullptr;

}  // namespace

void capture_stdout() {
    if (stdout_buf) return;
    std::fflush(stdout);
    // Never destroyed: std::cout is flushed once more after every static object is gone (by
    // the last std::ios_base::Init), and a destroyed buffer would take that flush.
    stdout_buf = new StdoutBuf;
    std::cout.rdbuf(stdout_buf);
}

std::string finish_stdout() {
    std::cout.flush();
    int error = 0;
    bool failed = !std::cout;
    if (stdout_buf && stdout_buf->failed()) failed = true, error = stdout_buf->error();
    // Writers that use the C stream (gen) report their own errors; this catches the rest.
    if (std::fflush(stdout) != 0 || std::ferror(stdout)) {
        if (!failed) error = errno;
        failed = true;
    }
    if (!failed) return "";
    return std::string("cannot write standard output: ") + (error ? std::strerror(error) : "write error");
}

}  // namespace hullscope
