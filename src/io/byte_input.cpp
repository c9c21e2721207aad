#include "byte_input.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>

#include <sys/stat.h>

#include "hullscope/point_io.hpp"  // ReadError

namespace hullscope::io {

ByteInput::ByteInput(std::string_view bytes)
    : data_(bytes.data()), end_(bytes.size()), ended_(true), size_(bytes.size()) {}

ByteInput::ByteInput(std::FILE* file, std::string source) : file_(file), source_(std::move(source)) {
    struct stat st {};
    if (fstat(fileno(file), &st) == 0 && S_ISREG(st.st_mode)) size_ = static_cast<std::size_t>(st.st_size);
    data_ = buffer_.data();
}

bool ByteInput::want(std::size_t n) {
    while (end_ - begin_ < n) {
        if (ended_) return false;
        // Keep the buffered bytes at the front, in a buffer with room for n and a piece more.
        if (begin_ > 0) {
            std::memmove(buffer_.data(), buffer_.data() + begin_, end_ - begin_);
            dropped_ += begin_;
            end_ -= begin_;
            begin_ = 0;
        }
        // Room for n (a piece at least): from here the buffer holds fewer than n bytes.
        if (buffer_.size() < std::max(n, kPiece)) buffer_.resize(std::max({n, kPiece, 2 * buffer_.size()}));
        data_ = buffer_.data();
        const std::size_t got = std::fread(buffer_.data() + end_, 1, buffer_.size() - end_, file_);
        end_ += got;
        if (got == 0) {
            if (std::ferror(file_)) {
                const int err = errno;
                throw ReadError(source_ + ": cannot read: " + std::strerror(err));
            }
            ended_ = true;
        }
    }
    return true;
}

bool ByteInput::skip(std::size_t n) {
    while (n > 0) {
        if (begin_ == end_ && !want(1)) return false;
        const std::size_t step = std::min(n, end_ - begin_);
        begin_ += step;
        n -= step;
    }
    return true;
}

}  // namespace hullscope::io
