#include "hullscope/gif_animation.hpp"

#include <gif_lib.h>

#include <cmath>
#include <exception>
#include <stdexcept>
#include <string_view>
#include <vector>

#include "hullscope/output_file.hpp"

namespace hullscope {

struct GifAnimation::State {
    OutputFile file;
    GifFileType* gif = nullptr;
    int width, height, delay_cs;
    std::size_t frames = 0, bytes = 0;
    std::exception_ptr write_error;  // thrown by the file inside giflib's callback, kept for after

    State(const std::string& path, int w, int h, int delay) : file(path), width(w), height(h), delay_cs(delay) {}

    // giflib's output: into the OutputFile; a failure is kept and giflib told (0 bytes written).
    static int put(GifFileType* gif, const GifByteType* bytes, int n) {
        auto* self = static_cast<State*>(gif->UserData);
        try {
            self->file.write(std::string_view(reinterpret_cast<const char*>(bytes), static_cast<std::size_t>(n)));
            self->bytes += static_cast<std::size_t>(n);
            return n;
        } catch (...) {
            self->write_error = std::current_exception();
            return 0;
        }
    }
    // After a giflib call failed: the file's own error if it was one, else giflib's.
    [[noreturn]] void fail(const char* what, int error) {
        if (write_error) std::rethrow_exception(write_error);
        const char* text = GifErrorString(error);
        throw WriteError(std::string("cannot write the animation: ") + what + ": " + (text ? text : "giflib error"));
    }
    void check(int result, const char* what) {
        if (result == GIF_ERROR) fail(what, gif ? gif->Error : 0);
    }
};

GifAnimation::GifAnimation(const std::string& path, int width, int height, double fps) {
    if (!(fps >= 0.5 && fps <= 50)) throw std::invalid_argument("the frame rate must be from 0.5 to 50");
    const int delay = static_cast<int>(std::lround(100.0 / fps));
    s_ = std::make_unique<State>(path, width, height, delay);
    int error = 0;
    s_->gif = EGifOpen(s_.get(), &State::put, &error);
    if (!s_->gif) s_->fail("open", error);
    EGifSetGifVersion(s_->gif, true);  // GIF89a: the delays and the loop need it
    s_->check(EGifPutScreenDesc(s_->gif, width, height, 8, 0, nullptr), "the screen descriptor");
    // Loop for ever: the NETSCAPE2.0 application extension, repeat count 0.
    static const GifByteType netscape[] = {'N', 'E', 'T', 'S', 'C', 'A', 'P', 'E', '2', '.', '0'};
    static const GifByteType forever[] = {1, 0, 0};
    s_->check(EGifPutExtensionLeader(s_->gif, APPLICATION_EXT_FUNC_CODE), "the loop");
    s_->check(EGifPutExtensionBlock(s_->gif, sizeof netscape, netscape), "the loop");
    s_->check(EGifPutExtensionBlock(s_->gif, sizeof forever, forever), "the loop");
    s_->check(EGifPutExtensionTrailer(s_->gif), "the loop");
}

GifAnimation::~GifAnimation() {
    if (s_ && s_->gif) {
        int error = 0;
        EGifCloseFile(s_->gif, &error);  // unfinished: the OutputFile discards what was written
    }
}

std::size_t GifAnimation::frames() const { return s_->frames; }

void GifAnimation::add(const Image& frame) {
    State& s = *s_;
    if (frame.width != s.width || frame.height != s.height)
        throw std::invalid_argument("an animation's frames are all of one size");
    const std::size_t n = std::size_t(s.width) * s.height;
    std::vector<GifByteType> r(n), g(n), b(n), indices(n);
    for (std::size_t i = 0; i < n; ++i) r[i] = frame.rgba[4 * i], g[i] = frame.rgba[4 * i + 1], b[i] = frame.rgba[4 * i + 2];
    GifColorType palette[256];
    int colours = 256;
    if (GifQuantizeBuffer(static_cast<unsigned>(s.width), static_cast<unsigned>(s.height), &colours, r.data(), g.data(),
                          b.data(), indices.data(), palette) == GIF_ERROR)
        throw WriteError("cannot write the animation: giflib could not reduce a frame to 256 colours");
    ColorMapObject* map = GifMakeMapObject(256, palette);
    if (!map) throw std::bad_alloc();
    GraphicsControlBlock gcb{};
    gcb.DisposalMode = DISPOSE_DO_NOT;
    gcb.DelayTime = s.delay_cs;
    gcb.TransparentColor = NO_TRANSPARENT_COLOR;
    GifByteType extension[4];
    const std::size_t length = EGifGCBToExtension(&gcb, extension);
    int result = EGifPutExtension(s.gif, GRAPHICS_EXT_FUNC_CODE, static_cast<int>(length), extension);
    if (result != GIF_ERROR) result = EGifPutImageDesc(s.gif, 0, 0, s.width, s.height, false, map);
    for (int y = 0; y < s.height && result != GIF_ERROR; ++y)
        result = EGifPutLine(s.gif, indices.data() + std::size_t(y) * s.width, s.width);
    GifFreeMapObject(map);
    s.check(result, "a frame");
    ++s.frames;
}

std::size_t GifAnimation::finish() {
    State& s = *s_;
    int error = 0;
    const int result = EGifCloseFile(s.gif, &error);
    s.gif = nullptr;  // freed by EGifCloseFile, either way
    if (result == GIF_ERROR) s.fail("its end", error);
    s.file.commit();
    return s.bytes;
}

}  // namespace hullscope
