#include "hullscope/renderer.hpp"

#include <algorithm>
#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include <glm/gtc/type_ptr.hpp>

#include "embedded.hpp"

namespace hullscope {

namespace {

GLuint compile(const GlApi& gl, GLenum type, const char* name) {
    std::string_view text = embedded::shader(name);
    if (text.empty()) throw RenderError(std::string("shader ") + name + " is not embedded");
    GLuint shader = gl.CreateShader(type);
    const char* src = text.data();
    const GLint len = static_cast<GLint>(text.size());
    gl.ShaderSource(shader, 1, &src, &len);
    gl.CompileShader(shader);
    GLint ok = 0;
    gl.GetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        char log[2048] = {};
        gl.GetShaderInfoLog(shader, sizeof log, nullptr, log);
        gl.DeleteShader(shader);
        throw RenderError(std::string("shader ") + name + " does not compile: " + log);
    }
    return shader;
}

struct Program {
    GLuint id = 0;
    GLint view_projection = -1, viewport = -1, depth_bias = -1, rim_px = -1, eye = -1, lit = -1,
          back_dim = -1;
};

Program link(const GlApi& gl, const char* vert, const char* frag) {
    GLuint vs = compile(gl, GL_VERTEX_SHADER, vert);
    GLuint fs = compile(gl, GL_FRAGMENT_SHADER, frag);
    Program p;
    p.id = gl.CreateProgram();
    gl.AttachShader(p.id, vs);
    gl.AttachShader(p.id, fs);
    gl.LinkProgram(p.id);
    gl.DeleteShader(vs);
    gl.DeleteShader(fs);
    GLint ok = 0;
    gl.GetProgramiv(p.id, GL_LINK_STATUS, &ok);
    if (!ok) {
        char log[2048] = {};
        gl.GetProgramInfoLog(p.id, sizeof log, nullptr, log);
        throw RenderError(std::string("shaders ") + vert + " + " + frag + " do not link: " + log);
    }
    p.view_projection = gl.GetUniformLocation(p.id, "view_projection");
    p.viewport = gl.GetUniformLocation(p.id, "viewport");
    p.depth_bias = gl.GetUniformLocation(p.id, "depth_bias");
    p.rim_px = gl.GetUniformLocation(p.id, "rim_px");
    p.eye = gl.GetUniformLocation(p.id, "eye");
    p.lit = gl.GetUniformLocation(p.id, "lit");
    p.back_dim = gl.GetUniformLocation(p.id, "back_dim");
    return p;
}

const void* offset(std::size_t bytes) { return reinterpret_cast<const void*>(bytes); }

}  // namespace

struct Renderer::Impl {
    Program points, segments, faces;
    GLuint strip_vbo = 0;                   // the corners every segment instance shares
    GLuint point_vao = 0, point_vbo = 0;
    GLuint segment_vao = 0, segment_vbo = 0;
    GLuint face_vao = 0, face_vbo = 0;
};

Renderer::Renderer(const GlApi& gl) : gl_(gl), impl_(std::make_unique<Impl>()) {
    Impl& m = *impl_;
    m.points = link(gl, "points.vert", "points.frag");
    m.segments = link(gl, "segments.vert", "segments.frag");
    m.faces = link(gl, "faces.vert", "faces.frag");

    // The two triangles of a segment's quad: x 0 at a, 1 at b; y -1 / +1 across.
    const float strip[] = {0, -1, 1, -1, 1, 1, 0, -1, 1, 1, 0, 1};
    gl.GenBuffers(1, &m.strip_vbo);
    gl.BindBuffer(GL_ARRAY_BUFFER, m.strip_vbo);
    gl.BufferData(GL_ARRAY_BUFFER, sizeof strip, strip, GL_STATIC_DRAW);

    // One vertex attribute of `vao`, read from `vbo`: per vertex, or per instance (divisor 1).
    auto attribute = [&](GLuint vao, GLuint vbo, GLuint attrib, GLint size, GLenum type, GLboolean norm,
                         GLsizei stride, std::size_t at, GLuint divisor = 0) {
        gl.BindVertexArray(vao);
        gl.BindBuffer(GL_ARRAY_BUFFER, vbo);
        gl.EnableVertexAttribArray(attrib);
        gl.VertexAttribPointer(attrib, size, type, norm, stride, offset(at));
        if (divisor) gl.VertexAttribDivisor(attrib, divisor);
    };
    GLuint vaos[3], vbos[3];
    gl.GenVertexArrays(3, vaos);
    gl.GenBuffers(3, vbos);
    m.point_vao = vaos[0], m.segment_vao = vaos[1], m.face_vao = vaos[2];
    m.point_vbo = vbos[0], m.segment_vbo = vbos[1], m.face_vbo = vbos[2];

    constexpr GLsizei ps = sizeof(PointSprite);
    attribute(m.point_vao, m.point_vbo, 0, 3, GL_FLOAT, GL_FALSE, ps, offsetof(PointSprite, position));
    attribute(m.point_vao, m.point_vbo, 1, 1, GL_FLOAT, GL_FALSE, ps, offsetof(PointSprite, size_px));
    attribute(m.point_vao, m.point_vbo, 2, 4, GL_UNSIGNED_BYTE, GL_TRUE, ps, offsetof(PointSprite, color));

    constexpr GLsizei ss = sizeof(Segment);
    attribute(m.segment_vao, m.strip_vbo, 0, 2, GL_FLOAT, GL_FALSE, 0, 0);
    attribute(m.segment_vao, m.segment_vbo, 1, 3, GL_FLOAT, GL_FALSE, ss, offsetof(Segment, a), 1);
    attribute(m.segment_vao, m.segment_vbo, 2, 3, GL_FLOAT, GL_FALSE, ss, offsetof(Segment, b), 1);
    attribute(m.segment_vao, m.segment_vbo, 3, 1, GL_FLOAT, GL_FALSE, ss, offsetof(Segment, width_px), 1);
    attribute(m.segment_vao, m.segment_vbo, 4, 4, GL_UNSIGNED_BYTE, GL_TRUE, ss, offsetof(Segment, color), 1);

    constexpr GLsizei fs = sizeof(FaceVertex);
    attribute(m.face_vao, m.face_vbo, 0, 3, GL_FLOAT, GL_FALSE, fs, offsetof(FaceVertex, position));
    attribute(m.face_vao, m.face_vbo, 1, 3, GL_FLOAT, GL_FALSE, fs, offsetof(FaceVertex, normal));
    attribute(m.face_vao, m.face_vbo, 2, 4, GL_UNSIGNED_BYTE, GL_TRUE, fs, offsetof(FaceVertex, color));
    gl.BindVertexArray(0);
    static_assert(sizeof(PointSprite) == 20 && sizeof(Segment) == 32 && sizeof(FaceVertex) == 28);
}

Renderer::~Renderer() {
    Impl& m = *impl_;
    const GLuint buffers[] = {m.strip_vbo, m.point_vbo, m.segment_vbo, m.face_vbo};
    gl_.DeleteBuffers(4, buffers);
    const GLuint vaos[] = {m.point_vao, m.segment_vao, m.face_vao};
    gl_.DeleteVertexArrays(3, vaos);
    gl_.DeleteProgram(m.points.id);
    gl_.DeleteProgram(m.segments.id);
    gl_.DeleteProgram(m.faces.id);
}

std::vector<DrawCall> draw_calls(const Scene& scene, std::size_t max_primitives) {
    using Layer = DrawCall::Layer;
    max_primitives = std::max<std::size_t>(max_primitives, 1);
    std::vector<DrawCall> calls{{Layer::Clear, 0, 0}};
    auto add = [&](Layer layer, std::size_t count) {
        for (std::size_t first = 0; first < count; first += max_primitives)
            calls.push_back({layer, first, std::min(max_primitives, count - first)});
    };
    add(Layer::Points, scene.points.size());
    add(Layer::Edges, scene.edges.size());
    add(Layer::BackFaces, scene.faces.size() / 3);
    add(Layer::FrontFaces, scene.faces.size() / 3);
    add(Layer::TopFaces, scene.top_faces.size() / 3);
    add(Layer::TopSegments, scene.top_segments.size());
    add(Layer::TopPoints, scene.top_points.size());
    return calls;
}

void Renderer::draw(const Scene& scene, const Camera& camera, int width, int height) {
    draw(scene, camera, width, height, draw_calls(scene));
}

void Renderer::draw(const Scene& scene, const Camera& camera, int width, int height,
                    std::span<const DrawCall> calls) {
    const GlApi& gl = gl_;
    Impl& m = *impl_;
    const ViewTransform view =
        view_transform(camera, static_cast<double>(width) / static_cast<double>(height), scene.space);
    const glm::mat4& vp = view.view_projection;
    const glm::vec3 eye = view.eye;

    gl.Viewport(0, 0, width, height);
    gl.Enable(GL_BLEND);
    gl.BlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    gl.Disable(GL_CULL_FACE);
    gl.Disable(GL_SCISSOR_TEST);
    gl.Enable(GL_PROGRAM_POINT_SIZE);  // sizes from the vertex shader
    gl.DepthFunc(GL_LESS);

    auto use = [&](const Program& p) {
        gl.UseProgram(p.id);
        gl.UniformMatrix4fv(p.view_projection, 1, GL_FALSE, glm::value_ptr(vp));
        if (p.viewport >= 0) gl.Uniform2f(p.viewport, static_cast<float>(width), static_cast<float>(height));
    };
    // Each call uploads only its own range, so that a picture drawn in many calls uploads
    // every primitive once.
    auto draw_points = [&](const std::vector<PointSprite>& points, const DrawCall& c, float bias) {
        use(m.points);
        gl.Uniform1f(m.points.depth_bias, bias * view.depth_per_bias);
        gl.Uniform1f(m.points.rim_px, 1.0f);
        gl.BindVertexArray(m.point_vao);
        gl.BindBuffer(GL_ARRAY_BUFFER, m.point_vbo);
        gl.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(c.count * sizeof(PointSprite)),
                      points.data() + c.first, GL_STREAM_DRAW);
        gl.DrawArrays(GL_POINTS, 0, static_cast<GLsizei>(c.count));
    };
    auto draw_segments = [&](const std::vector<Segment>& segments, const DrawCall& c, float bias) {
        use(m.segments);
        gl.Uniform1f(m.segments.depth_bias, bias * view.depth_per_bias);
        gl.BindVertexArray(m.segment_vao);
        gl.BindBuffer(GL_ARRAY_BUFFER, m.segment_vbo);
        gl.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(c.count * sizeof(Segment)),
                      segments.data() + c.first, GL_STREAM_DRAW);
        gl.DrawArraysInstanced(GL_TRIANGLES, 0, 6, static_cast<GLsizei>(c.count));
    };
    auto draw_faces = [&](const std::vector<FaceVertex>& faces, const DrawCall& c, float lit) {
        use(m.faces);
        gl.Uniform3f(m.faces.eye, eye.x, eye.y, eye.z);
        gl.Uniform1f(m.faces.lit, lit);
        gl.Uniform1f(m.faces.back_dim, 0.6f);
        gl.BindVertexArray(m.face_vao);
        gl.BindBuffer(GL_ARRAY_BUFFER, m.face_vbo);
        gl.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(c.count * 3 * sizeof(FaceVertex)),
                      faces.data() + c.first * 3, GL_STREAM_DRAW);
        gl.DrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(c.count * 3));
    };

    using Layer = DrawCall::Layer;
    for (const DrawCall& c : calls) {
        // Opaque things first, writing depth: points, then edges nudged towards the eye so
        // that the faces drawn next do not cover them. Then the translucent faces, without
        // writing depth: Scene::faces is a convex surface, so its back faces all lie behind its
        // front faces, and drawing the back ones first blends correctly. On top of everything,
        // with no depth test: highlights, then the markers.
        const bool depth_tested = c.layer <= Layer::FrontFaces;
        if (depth_tested) gl.Enable(GL_DEPTH_TEST);
        else gl.Disable(GL_DEPTH_TEST);
        gl.DepthMask(c.layer == Layer::BackFaces || c.layer == Layer::FrontFaces ? GL_FALSE : GL_TRUE);
        switch (c.layer) {
        case Layer::Clear:
            gl.ClearColor(scene.background.r / 255.0f, scene.background.g / 255.0f,
                          scene.background.b / 255.0f, 1.0f);
            gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
            break;
        // Biases: the share of the distance from the eye (of the view's height, orthographic)
        // that points and edges are moved toward it.
        case Layer::Points: draw_points(scene.points, c, 3e-3f); break;
        case Layer::Edges: draw_segments(scene.edges, c, 2e-3f); break;
        case Layer::BackFaces:
        case Layer::FrontFaces:
            gl.Enable(GL_CULL_FACE);
            gl.FrontFace(GL_CCW);
            gl.CullFace(c.layer == Layer::BackFaces ? GL_FRONT : GL_BACK);
            draw_faces(scene.faces, c, scene.lit ? 1.0f : 0.0f);
            gl.Disable(GL_CULL_FACE);
            break;
        case Layer::TopFaces: draw_faces(scene.top_faces, c, 0.0f); break;
        case Layer::TopSegments: draw_segments(scene.top_segments, c, 0.0f); break;
        case Layer::TopPoints: draw_points(scene.top_points, c, 0.0f); break;
        }
    }
    gl.DepthMask(GL_TRUE);
    gl.BindVertexArray(0);
    gl.UseProgram(0);
}

OffscreenTarget::OffscreenTarget(const GlApi& gl, int width, int height, int samples)
    : gl_(gl), width_(width), height_(height) {
    GLint max_samples = 0;
    gl.GetIntegerv(GL_MAX_SAMPLES, &max_samples);
    samples = std::clamp(samples, 0, static_cast<int>(max_samples));
    // Single-sampled, the picture is drawn straight into the colour buffer that is read and
    // presented: a resolve would copy every pixel for nothing.
    const bool multisampled = samples > 0;
    GLuint rb[3] = {};
    gl.GenRenderbuffers(multisampled ? 3 : 2, rb);
    color_ = rb[0], depth_ = rb[1], msaa_color_ = multisampled ? rb[2] : 0;
    gl.BindRenderbuffer(GL_RENDERBUFFER, color_);
    gl.RenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
    gl.BindRenderbuffer(GL_RENDERBUFFER, depth_);
    gl.RenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_DEPTH_COMPONENT24, width, height);
    GLuint fb[2] = {};
    gl.GenFramebuffers(multisampled ? 2 : 1, fb);
    fbo_ = fb[0];
    gl.BindFramebuffer(GL_FRAMEBUFFER, fbo_);
    gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color_);
    if (multisampled) {
        draw_fbo_ = fb[1];
        gl.BindRenderbuffer(GL_RENDERBUFFER, msaa_color_);
        gl.RenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_RGBA8, width, height);
        gl.BindFramebuffer(GL_FRAMEBUFFER, draw_fbo_);
        gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, msaa_color_);
    } else {
        draw_fbo_ = fbo_;
    }
    gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_);
    const GLenum a = gl.CheckFramebufferStatus(GL_FRAMEBUFFER);
    gl.BindFramebuffer(GL_FRAMEBUFFER, fbo_);
    const GLenum b = gl.CheckFramebufferStatus(GL_FRAMEBUFFER);
    if (a != GL_FRAMEBUFFER_COMPLETE || b != GL_FRAMEBUFFER_COMPLETE) {
        release();  // no destructor runs for a constructor that throws
        throw RenderError("cannot make a " + std::to_string(width) + "x" + std::to_string(height) +
                          " framebuffer");
    }
}

OffscreenTarget::~OffscreenTarget() { release(); }

void OffscreenTarget::release() {
    const bool multisampled = draw_fbo_ != fbo_;
    const GLuint fb[] = {fbo_, draw_fbo_};
    gl_.DeleteFramebuffers(multisampled ? 2 : 1, fb);
    const GLuint rb[] = {color_, depth_, msaa_color_};
    gl_.DeleteRenderbuffers(multisampled ? 3 : 2, rb);
}

void OffscreenTarget::bind() {
    gl_.BindFramebuffer(GL_FRAMEBUFFER, draw_fbo_);
    gl_.Viewport(0, 0, width_, height_);
}

Image OffscreenTarget::read() {
    resolve();
    gl_.BindFramebuffer(GL_READ_FRAMEBUFFER, fbo_);
    Image image(width_, height_);
    std::vector<std::uint8_t> rows(image.rgba.size());
    gl_.PixelStorei(GL_PACK_ALIGNMENT, 1);
    gl_.ReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, rows.data());
    // GL's first row is the bottom one.
    const std::size_t stride = std::size_t(width_) * 4;
    for (int y = 0; y < height_; ++y)
        std::copy_n(rows.data() + std::size_t(height_ - 1 - y) * stride, stride, image.pixel(0, y));
    gl_.BindFramebuffer(GL_FRAMEBUFFER, draw_fbo_);
    return image;
}

void OffscreenTarget::resolve() {
    if (draw_fbo_ == fbo_) return;
    gl_.BindFramebuffer(GL_READ_FRAMEBUFFER, draw_fbo_);
    gl_.BindFramebuffer(GL_DRAW_FRAMEBUFFER, fbo_);
    gl_.BlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
}

void OffscreenTarget::present(unsigned framebuffer, int x, int y) {
    // From the resolved copy: a multisampled read would have to keep its rectangle.
    gl_.BindFramebuffer(GL_READ_FRAMEBUFFER, fbo_);
    gl_.BindFramebuffer(GL_DRAW_FRAMEBUFFER, framebuffer);
    gl_.BlitFramebuffer(0, 0, width_, height_, x, y, x + width_, y + height_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    gl_.BindFramebuffer(GL_FRAMEBUFFER, framebuffer);
}

void OffscreenTarget::present(unsigned framebuffer, int x, int y, int w, int h) {
    gl_.BindFramebuffer(GL_READ_FRAMEBUFFER, fbo_);
    gl_.BindFramebuffer(GL_DRAW_FRAMEBUFFER, framebuffer);
    gl_.BlitFramebuffer(0, 0, width_, height_, x, y, x + w, y + h, GL_COLOR_BUFFER_BIT, GL_LINEAR);
    gl_.BindFramebuffer(GL_FRAMEBUFFER, framebuffer);
}

namespace {
std::string gl_string(const GlApi& gl, GLenum name) {
    const GLubyte* s = gl.GetString(name);
    return s ? reinterpret_cast<const char*>(s) : "";
}
}  // namespace

std::string gl_renderer_string(const GlApi& gl) { return gl_string(gl, GL_RENDERER); }
std::string gl_version_string(const GlApi& gl) { return gl_string(gl, GL_VERSION); }

bool is_software_renderer(std::string_view gl_renderer) {
    for (std::string_view name : {"llvmpipe", "softpipe", "Software Rasterizer"})
        if (gl_renderer.find(name) != std::string_view::npos) return true;
    return false;
}

}  // namespace hullscope
