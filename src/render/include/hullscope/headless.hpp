// Frames to images with no display: an off-screen context, the renderer and the overlay.
#pragma once

#include <cstddef>
#include <cstdint>

#include <memory>
#include <string>

#include "hullscope/camera.hpp"
#include "hullscope/image.hpp"
#include "hullscope/overlay.hpp"
#include "hullscope/scene.hpp"

namespace hullscope {

// The primitives a picture is drawn in at a time, each part finished before the next: llvmpipe
// keeps a draw's shaded vertices and binned primitives until it is rasterized, so a large hull
// drawn in one go held several times its scene. The pixels are the same however it is cut.
inline constexpr std::size_t kHeadlessPartSize = 16384;

class HeadlessRenderer {
public:
    HeadlessRenderer();  // throws RenderError when no off-screen context can be made
    ~HeadlessRenderer();
    HeadlessRenderer(const HeadlessRenderer&) = delete;
    HeadlessRenderer& operator=(const HeadlessRenderer&) = delete;

    // part_size: draw the scene as its draw_calls() of that many primitives, one at a time
    // (SIZE_MAX: in one go).
    Image render(const Scene& scene, const OverlayContent& overlay, const Camera& camera, int width,
                 int height, std::size_t part_size = kHeadlessPartSize);

    // The overlay's text and marks at `scale` times their size (1 to 4), as presentation mode
    // draws them.
    void set_text_scale(float scale);

    std::string gl_renderer() const;  // GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)"
    std::string gl_version() const;   // GL_VERSION, e.g. "4.5 (Core Profile) Mesa 22.3.6"

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace hullscope
