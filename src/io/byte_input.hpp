// Bytes read front to back, from memory or from a file, a piece at a time: a reader looks at
// what is buffered, asks for more when it needs it, and drops what it is done with, so that a
// file is never held whole (the point and trace readers). Internal to src/io.
#pragma once

#include <cstddef>
#include <cstdio>
#include <optional>
#include <string>
#include <string_view>

namespace hullscope::io {

class ByteInput {
public:
    // All the bytes at once; nothing is copied.
    explicit ByteInput(std::string_view bytes);
    // A file, not owned, read in pieces; `source` names it in errors. Its size is known
    // beforehand when it is a regular file.
    ByteInput(std::FILE* file, std::string source);
    ByteInput(const ByteInput&) = delete;
    ByteInput& operator=(const ByteInput&) = delete;

    // The bytes read and not yet dropped; valid until the next want() or drop().
    std::string_view buffered() const { return {data_ + begin_, end_ - begin_}; }
    // Reads until at least n bytes are buffered; false when the input ends first. Throws
    // ReadError when the file cannot be read.
    bool want(std::size_t n);
    void drop(std::size_t n) { begin_ += n; }  // n <= buffered().size()
    // Drops n bytes, reading them first where they are not buffered; false when the input
    // ends first (then everything is dropped).
    bool skip(std::size_t n);
    // The offset of buffered() from the first byte of the input.
    std::size_t offset() const { return dropped_ + begin_; }
    // Nothing buffered and nothing more to read.
    bool at_end() { return !want(1); }
    // The whole input's size, when known beforehand (memory, a regular file).
    std::optional<std::size_t> size() const { return size_; }

private:
    static constexpr std::size_t kPiece = std::size_t(1) << 20;
    std::FILE* file_ = nullptr;
    std::string source_;
    std::string buffer_;          // a file's bytes: [begin_, end_) of data_ are buffered
    const char* data_ = nullptr;  // buffer_.data(), or the bytes given
    std::size_t begin_ = 0, end_ = 0;
    std::size_t dropped_ = 0;     // bytes before data_
    bool ended_ = false;
    std::optional<std::size_t> size_;
};

}  // namespace hullscope::io
