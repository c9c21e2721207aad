// The renderer: screenshots of telling steps compared with golden images in tests/golden/, and
// the pieces that need no GL (PNG files, the camera).
//
// Goldens: tests/golden/NAME.png, with NAME.renderer.txt holding the GL_RENDERER and GL_VERSION
// that drew it. A frame matches when at most kMaxDifferingShare of its pixels differ from the
// golden by more than kChannelTolerance in some channel; the same renderer gives identical
// pixels, the tolerance absorbs small rasterisation differences between Mesa versions. On a
// mismatch the actual image and a diff (differing pixels red over a dimmed golden) are written
// to render-out/ in the build folder. HULLSCOPE_UPDATE_GOLDENS=1 rewrites the goldens instead.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>

#include "hullscope/camera.hpp"
#include "hullscope/headless.hpp"
#include "hullscope/image.hpp"
#include "hullscope/renderer.hpp"
#include "hullscope/replay.hpp"
#include "hullscope/replay_scene.hpp"

namespace hullscope {
namespace {

namespace fs = std::filesystem;

constexpr int kChannelTolerance = 16;          // out of 255
constexpr double kMaxDifferingShare = 0.002;   // 0.2% of the pixels
constexpr int kWidth = 800, kHeight = 450;

const fs::path kGoldens = HULLSCOPE_GOLDEN_DIR;
const fs::path kOut = HULLSCOPE_RENDER_OUT_DIR;

bool updating() {
    const char* v = std::getenv("HULLSCOPE_UPDATE_GOLDENS");
    return v && std::string(v) == "1";
}

// One context for the whole suite: making one costs more than a frame.
HeadlessRenderer& renderer() {
    static std::unique_ptr<HeadlessRenderer> r = std::make_unique<HeadlessRenderer>();
    return *r;
}

// The step just after the nth (1-based) event named type; the last step for "final".
std::size_t step_of(const Replay& replay, const std::string& type, int nth) {
    if (type == "final") return replay.step_count() - 1;
    std::size_t seen = 0;
    if (auto step = step_after_event(replay.log(), type, static_cast<std::size_t>(nth), &seen)) return *step;
    ADD_FAILURE() << "the run has " << seen << " " << type << " events, not " << nth;
    return 0;
}

struct Shot {
    Image image;
    std::string event;  // the type of the event that led to the step
    int dimension = 3;
};

Shot shoot(const std::string& input, const std::string& type, int nth, FrameOptions options = {}) {
    Replay replay(open_run((kGoldens / "inputs" / input).string()));
    replay.seek(step_of(replay, type, nth));
    ReplayScene scenes(replay);
    options.source = input;
    Frame frame = scenes.build(options);
    Camera camera = scenes.camera(kWidth, kHeight);
    Shot shot;
    shot.image = renderer().render(frame.scene, frame.overlay, camera, kWidth, kHeight);
    shot.event = std::string(replay.state().event_type());
    shot.dimension = replay.state().dimension();
    return shot;
}

std::string renderer_text() { return renderer().gl_renderer() + "\n" + renderer().gl_version() + "\n"; }

std::string read_text(const fs::path& path) {
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

// A frame that is all one colour, or nearly, is a bug whatever the golden says.
void expect_a_picture(const Image& image) {
    std::size_t background = 0;
    const std::uint8_t* bg = image.pixel(image.width - 1, image.height - 1);
    for (std::size_t i = 0; i < image.rgba.size(); i += 4)
        background += std::equal(bg, bg + 3, image.rgba.data() + i);
    const double share = static_cast<double>(background) / (image.rgba.size() / 4);
    EXPECT_LT(share, 0.97) << "the frame is almost all background";
    EXPECT_GT(share, 0.2) << "the frame has almost no background: clipped or zoomed in";
}

void compare_with_golden(const std::string& name, const Image& actual) {
    const fs::path golden = kGoldens / (name + ".png");
    const fs::path renderer_file = kGoldens / (name + ".renderer.txt");
    if (updating()) {
        std::string error;
        ASSERT_TRUE(write_png(golden.string(), actual, &error)) << error;
        std::ofstream(renderer_file) << renderer_text();
        std::cout << "rewrote " << golden << '\n';
        return;
    }
    Image expected;
    std::string error;
    ASSERT_TRUE(read_png(golden.string(), expected, &error))
        << error << "\n(run with HULLSCOPE_UPDATE_GOLDENS=1 to make the golden)";
    const std::string drawn_by = read_text(renderer_file);
    ASSERT_EQ(expected.width, actual.width);
    ASSERT_EQ(expected.height, actual.height);
    Image diff(actual.width, actual.height);
    std::size_t differing = 0;
    int worst = 0;
    for (std::size_t i = 0; i < actual.rgba.size(); i += 4) {
        int d = 0;
        for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(actual.rgba[i + c] - expected.rgba[i + c]));
        worst = std::max(worst, d);
        const bool differs = d > kChannelTolerance;
        differing += differs;
        for (int c = 0; c < 3; ++c) diff.rgba[i + c] = static_cast<std::uint8_t>(expected.rgba[i + c] / 3);
        if (differs) diff.rgba[i] = 255, diff.rgba[i + 1] = 0, diff.rgba[i + 2] = 0;
        diff.rgba[i + 3] = 255;
    }
    const double share = static_cast<double>(differing) / (actual.rgba.size() / 4);
    if (share <= kMaxDifferingShare) return;
    fs::create_directories(kOut);
    const fs::path actual_path = kOut / (name + ".actual.png"), diff_path = kOut / (name + ".diff.png");
    write_png(actual_path.string(), actual);
    write_png(diff_path.string(), diff);
    ADD_FAILURE() << name << ": " << differing << " pixels (" << share * 100 << "%, allowed "
                  << kMaxDifferingShare * 100 << "%) differ by more than " << kChannelTolerance
                  << " (worst " << worst << ")\n  golden drawn by: " << drawn_by
                  << "  this run:        " << renderer_text() << "  actual: " << actual_path
                  << "\n  diff:   " << diff_path
                  << "\n  (HULLSCOPE_UPDATE_GOLDENS=1 rewrites the goldens if the change is meant)";
}

void golden(const std::string& name, const Shot& shot) {
    expect_a_picture(shot.image);
    compare_with_golden(name, shot.image);
}

// ---- screenshots --------------------------------------------------------------------------------

TEST(RenderGolden, FirstHorizon) {
    Shot s = shoot("ball200.txt", "horizon", 1);
    EXPECT_EQ(s.event, "horizon");
    golden("first_horizon", s);
}

TEST(RenderGolden, CubeCoplanarMerge) {  // a 3x3x3 lattice: its faces merge into a cube's squares
    FrameOptions labels;
    labels.face_labels = true;
    Shot s = shoot("lattice3.txt", "merge", 1, labels);
    EXPECT_EQ(s.event, "merge");
    golden("cube_coplanar_merge", s);
}

TEST(RenderGolden, RepairedFace) {  // near-duplicate clusters: cone faces come out inverted
    Shot s = shoot("clusters100.txt", "inverted_face", 1);
    EXPECT_EQ(s.event, "inverted_face");
    golden("repaired_face", s);
}

TEST(RenderGolden, TwoDimensionalStep) {  // a 2-D input: edges for faces, seen flat
    FrameOptions labels;
    labels.point_labels = true;
    Shot s = shoot("square100.txt", "horizon", 3, labels);
    EXPECT_EQ(s.dimension, 2);
    golden("square_2d_horizon", s);
}

TEST(RenderGolden, FlatInput) {  // 3-D points on a plane: the 2-D hull in that plane
    Shot s = shoot("disc150.txt", "new_faces", 3);
    EXPECT_EQ(s.dimension, 2);
    golden("flat_disc_new_faces", s);
}

TEST(RenderGolden, FinalHull) {
    Shot s = shoot("ball200.txt", "final", 0);
    EXPECT_EQ(s.event, "done");
    golden("final_hull", s);
}

TEST(Render, SameArgumentsSamePixels) {
    // A different frame in between: GL state left over from one frame must not reach the next.
    Shot a = shoot("clusters100.txt", "merge", 5);
    FrameOptions labels;
    labels.point_labels = labels.face_labels = true;
    const Shot other = shoot("square100.txt", "horizon", 1, labels);
    Shot b = shoot("clusters100.txt", "merge", 5);
    EXPECT_FALSE(other.image.rgba == a.image.rgba);
    EXPECT_TRUE(a.image.rgba == b.image.rgba);
}

TEST(Render, PictureInPartsIsThePictureInOneGo) {
    // The viewer draws a heavy still picture over several frames (Renderer's DrawCall): every
    // layer cut into parts, each finished before the next, must give exactly the same pixels.
    for (const char* input : {"ball200.txt", "clusters100.txt", "lattice3.txt", "square100.txt"}) {
        Replay replay(open_run((kGoldens / "inputs" / input).string()));
        replay.seek(replay.step_count() / 2);
        ReplayScene scenes(replay);
        const Frame frame = scenes.build({});
        const Camera camera = scenes.camera(kWidth, kHeight);
        const Image whole = renderer().render(frame.scene, frame.overlay, camera, kWidth, kHeight);
        expect_a_picture(whole);
        const std::size_t calls = draw_calls(frame.scene, 7).size();
        EXPECT_GT(calls, 8u) << input;
        for (std::size_t part : {1, 7, 64}) {
            const Image parts = renderer().render(frame.scene, frame.overlay, camera, kWidth, kHeight, part);
            EXPECT_TRUE(parts.rgba == whole.rgba) << input << " in parts of " << part;
        }
    }
}

TEST(Render, CoreProfileContext) {
    const std::string version = renderer().gl_version();
    EXPECT_NE(version.find("Core Profile"), std::string::npos) << version;
    EXPECT_FALSE(renderer().gl_renderer().empty());
}

TEST(Render, OffscreenContextIsSoftware) {  // OSMesa rasterises on the CPU, whichever driver
    EXPECT_TRUE(is_software_renderer(renderer().gl_renderer())) << renderer().gl_renderer();
}

// ---- no GL ---------------------------------------------------------------------------------------

TEST(RenderInfo, SoftwareRendererNames) {
    EXPECT_TRUE(is_software_renderer("llvmpipe (LLVM 15.0.6, 256 bits)"));
    EXPECT_TRUE(is_software_renderer("softpipe"));
    EXPECT_TRUE(is_software_renderer("Software Rasterizer"));
    EXPECT_FALSE(is_software_renderer("NVIDIA GeForce RTX 3070/PCIe/SSE2"));
    EXPECT_FALSE(is_software_renderer("AMD Radeon RX 6800 (navi21, LLVM 15.0.6, DRM 3.49, 6.1.0)"));
    EXPECT_FALSE(is_software_renderer(""));
}

TEST(RenderPng, RoundTrip) {
    Image image(7, 5);
    for (std::size_t i = 0; i < image.rgba.size(); ++i)
        image.rgba[i] = i % 4 == 3 ? 255 : static_cast<std::uint8_t>(i * 37);
    fs::create_directories(kOut);
    const std::string path = (kOut / "roundtrip.png").string();
    std::string error;
    ASSERT_TRUE(write_png(path, image, &error)) << error;
    Image back;
    ASSERT_TRUE(read_png(path, back, &error)) << error;
    EXPECT_EQ(back.width, 7);
    EXPECT_EQ(back.height, 5);
    EXPECT_TRUE(back.rgba == image.rgba);
    EXPECT_FALSE(write_png((kOut / "no-such-dir" / "x.png").string(), image, &error));
    EXPECT_NE(error.find("no-such-dir"), std::string::npos);
}

TEST(RenderCamera, JsonOverDefaults) {
    Camera c;
    EXPECT_EQ(apply_camera_json(R"({"yaw": 10, "pitch": -5, "target": [1, 2, 3], "orthographic": true})", c), "");
    EXPECT_EQ(c.yaw, 10.0f);
    EXPECT_EQ(c.pitch, -5.0f);
    EXPECT_EQ(c.target, glm::dvec3(1, 2, 3));
    EXPECT_TRUE(c.orthographic);
    EXPECT_NE(apply_camera_json("[1]", c), "");
    EXPECT_NE(apply_camera_json(R"({"zoom": 2})", c).find("unknown field 'zoom'"), std::string::npos);
    EXPECT_NE(apply_camera_json(R"({"pitch": 100})", c), "");
    EXPECT_NE(apply_camera_json(R"({"distance": -1})", c), "");
}

TEST(RenderCamera, FramedSphereIsInView) {
    for (float aspect : {0.5f, 1.0f, 16.0f / 9.0f}) {
        const Sphere sphere{{5, 0, 0}, 2};
        Camera c = frame_sphere(sphere, aspect);
        const glm::mat4 vp = view_transform(c, aspect, frame_space(c, sphere)).view_projection;
        for (glm::vec3 d : {glm::vec3(2, 0, 0), glm::vec3(-2, 0, 0), glm::vec3(0, 2, 0), glm::vec3(0, 0, 2),
                            glm::vec3(0, 0, -2), glm::vec3(0, -2, 0)}) {
            // The frame's coordinates are about the target, which is the sphere's centre.
            glm::vec4 p = vp * glm::vec4(d / static_cast<float>(frame_space(c, sphere).unit), 1.0f);
            EXPECT_LE(std::abs(p.x / p.w), 1.0f);
            EXPECT_LE(std::abs(p.y / p.w), 1.0f);
            EXPECT_LE(std::abs(p.z / p.w), 1.0f) << "within the depth range";
            EXPECT_GT(p.w, 0.0f);
        }
    }
}

}  // namespace
}  // namespace hullscope
