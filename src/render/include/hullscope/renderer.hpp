// Draws a Scene with OpenGL 3.3 core into the framebuffer bound, and off-screen targets to
// read frames back from.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "hullscope/camera.hpp"
#include "hullscope/gl_api.hpp"
#include "hullscope/image.hpp"
#include "hullscope/scene.hpp"

namespace hullscope {

class RenderError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// One part of a picture: the clear, or a range of one layer's primitives (points, segments or
// triangles), in the order the layers are drawn. A picture drawn as its calls one after
// another, in any number of draw()s, is the picture one draw() makes: the viewer spreads a
// heavy still picture over several frames that way, each within a time budget.
struct DrawCall {
    enum class Layer { Clear, Points, Edges, BackFaces, FrontFaces, TopFaces, TopSegments, TopPoints };
    Layer layer = Layer::Clear;
    std::size_t first = 0, count = 0;
};

// The calls of a whole picture, each layer cut into parts of at most max_primitives.
std::vector<DrawCall> draw_calls(const Scene& scene, std::size_t max_primitives = SIZE_MAX);

class Renderer {
public:
    // Compiles the shaders (embedded from shaders/) in the current context. Throws RenderError.
    explicit Renderer(const GlApi& gl);
    ~Renderer();
    Renderer(const Renderer&) = delete;
    Renderer& operator=(const Renderer&) = delete;

    // Clears and draws into the framebuffer bound, over a viewport of width x height.
    void draw(const Scene& scene, const Camera& camera, int width, int height);
    // Only these parts of the picture (see DrawCall), in order.
    void draw(const Scene& scene, const Camera& camera, int width, int height,
              std::span<const DrawCall> calls);


private:
    struct Impl;
    const GlApi& gl_;
    std::unique_ptr<Impl> impl_;
};

// A multisampled colour+depth framebuffer of a fixed size, resolved and read back as an Image.
class OffscreenTarget {
public:
    OffscreenTarget(const GlApi& gl, int width, int height, int samples = 4);  // throws RenderError
    ~OffscreenTarget();
    OffscreenTarget(const OffscreenTarget&) = delete;
    OffscreenTarget& operator=(const OffscreenTarget&) = delete;

    void bind();          // draw into it
    Image read();         // resolve the samples and read the pixels, top row first
    // For a window that redraws its 3-D view only on change: resolve() the samples once after
    // drawing, then present() the picture every frame into `framebuffer` (0: the window's)
    // with its lower left corner at (x, y).
    void resolve();
    void present(unsigned framebuffer, int x, int y);
    // The same, stretched (linearly filtered) to w x h: a picture drawn smaller to be quick.
    void present(unsigned framebuffer, int x, int y, int w, int h);
    int width() const { return width_; }
    int height() const { return height_; }

private:
    const GlApi& gl_;
    int width_, height_;
    // fbo_ holds the picture (color_); draw_fbo_ is drawn into: fbo_ itself when single-sampled,
    // else a multisampled one (msaa_color_) that resolve() copies into fbo_.
    unsigned fbo_ = 0, color_ = 0, depth_ = 0, draw_fbo_ = 0, msaa_color_ = 0;
    void release();  // deletes the GL objects
};

// GL_RENDERER / GL_VERSION of the current context, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)".
std::string gl_renderer_string(const GlApi& gl);
std::string gl_version_string(const GlApi& gl);
// Whether a GL_RENDERER string names one of Mesa's CPU rasterisers (llvmpipe, softpipe, swrast).
bool is_software_renderer(std::string_view gl_renderer);

}  // namespace hullscope
