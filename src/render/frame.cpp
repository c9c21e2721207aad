#include "hullscope/headless.hpp"

#include <optional>

#include "hullscope/offscreen_context.hpp"
#include "hullscope/renderer.hpp"

namespace hullscope {

struct HeadlessRenderer::Impl {
    std::unique_ptr<OffscreenContext> context;
    GlApi gl;
    std::optional<Renderer> renderer;
    std::optional<Overlay> overlay;
    std::optional<OffscreenTarget> target;
};

HeadlessRenderer::HeadlessRenderer() : impl_(std::make_unique<Impl>()) {
    Impl& m = *impl_;
    std::string error;
    m.context = create_offscreen_context(&error);
    if (!m.context) throw RenderError(error);
    std::string missing;
    if (!load_gl_api(m.gl, m.context->proc_address(), &missing))
        throw RenderError(std::string(m.context->backend()) + " lacks GL functions: " + missing);
    m.renderer.emplace(m.gl);
    m.overlay.emplace(m.gl);
}

HeadlessRenderer::~HeadlessRenderer() {
    // GL objects go before their context.
    Impl& m = *impl_;
    m.context->make_current();
    m.target.reset();
    m.overlay.reset();
    m.renderer.reset();
}

Image HeadlessRenderer::render(const Scene& scene, const OverlayContent& overlay, const Camera& camera,
                               int width, int height, std::size_t part_size) {
    Impl& m = *impl_;
    if (!m.context->make_current()) throw RenderError("cannot make the off-screen context current");
    if (!m.target || m.target->width() != width || m.target->height() != height) {
        m.target.reset();
        m.target.emplace(m.gl, width, height);
    }
    m.target->bind();
    if (part_size == SIZE_MAX) {
        m.renderer->draw(scene, camera, width, height);
    } else {  // each part finished before the next (see kHeadlessPartSize)
        for (const DrawCall& call : draw_calls(scene, part_size)) {
            m.renderer->draw(scene, camera, width, height, std::span(&call, 1));
            m.gl.Finish();
        }
    }
    m.overlay->draw(overlay, camera, width, height);
    return m.target->read();
}

void HeadlessRenderer::set_text_scale(float scale) {
    Impl& m = *impl_;
    if (!m.context->make_current()) throw RenderError("cannot make the off-screen context current");
    m.overlay->set_scale(scale);
}

std::string HeadlessRenderer::gl_renderer() const { return gl_renderer_string(impl_->gl); }
std::string HeadlessRenderer::gl_version() const { return gl_version_string(impl_->gl); }

}  // namespace hullscope
