// An animated GIF written frame by frame as the frames are drawn (`render --animate`): each
// frame the renderer's own picture, reduced to a 256-colour palette of its own by giflib's
// median cut, shown for 1/fps of a second, the whole looping. The frames are never all held,
// and the file is written whole or not at all (OutputFile): finish() puts it in place.
#pragma once

#include <cstddef>
#include <memory>
#include <string>

#include "hullscope/image.hpp"

namespace hullscope {

class GifAnimation {
public:
    // fps in [0.5, 50]: GIF delays are whole hundredths of a second, and viewers slow delays
    // below 2 to 10. Throws WriteError when the file cannot be opened.
    GifAnimation(const std::string& path, int width, int height, double fps);
    ~GifAnimation();
    GifAnimation(const GifAnimation&) = delete;
    GifAnimation& operator=(const GifAnimation&) = delete;

    // Adds a frame of the size given; throws WriteError (with the system's reason, or giflib's)
    // when it cannot be written, std::invalid_argument for another size.
    void add(const Image& frame);
    std::size_t frames() const;
    // Ends the file and puts it in place; its size in bytes. Throws WriteError.
    std::size_t finish();

private:
    struct State;
    std::unique_ptr<State> s_;
};

}  // namespace hullscope
