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

class HeadlessRenderer {
public:
    HeadlessRenderer();  // throws RenderError when no off-screen context can be made
    ~HeadlessRenderer();
    HeadlessRenderer(const HeadlessRenderer&) = delete;
    HeadlessRenderer& operator=(const HeadlessRenderer&) = delete;

    // part_size: draw the scene as its draw_calls() of that many primitives, one at a time.
    Image render(const Scene& scene, const OverlayContent& overlay, const Camera& camera, int width,
                 int height, std::size_t part_size = SIZE_MAX);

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
