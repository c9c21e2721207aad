// The renderer: screenshots of telling steps compared with golden images in tests/golden/; the
// same pictures of inputs scaled by 1e-39 to 1e30 and moved 1e15 extents away; a zoom of 10^13
// onto near-duplicates; and the pieces that need no GL (PNG files, the camera).
//
// Goldens: tests/golden/NAME.png, with NAME.renderer.txt holding the GL_RENDERER and GL_VERSION
// that drew it. A frame matches by compare_images' rule (image.hpp: at most 0.2% of its pixels
// differ from the golden by more than 16 of 255 in some channel), the one `render --compare`
// applies. On a mismatch the actual image and a diff (differing pixels red over a dimmed
// golden) are written to render-out/ in the build folder. HULLSCOPE_UPDATE_GOLDENS=1 rewrites the goldens instead.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>

#include "hullscope/camera.hpp"
#include "hullscope/headless.hpp"
#include "hullscope/image.hpp"
#include "hullscope/renderer.hpp"
#include "hullscope/replay.hpp"
#include "hullscope/replay_scene.hpp"
#include "hullscope/text.hpp"

namespace hullscope {
namespace {

namespace fs = std::filesystem;

// The same rule as `hullscope render --compare` (image.hpp).
constexpr ImageMatchRule kRule;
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

// The input's points mapped to p * scale + offset, with the run's own events (their one
// position, the inverted-face test's reference point, mapped alike): what a trace of the
// transformed input holds, but for the numbers in its captions and labels, kept so that the
// pictures can be the same.
struct Transform {
    double scale = 1;
    Vec3 offset{};
};

Shot shoot(const std::string& input, const std::string& type, int nth, FrameOptions options = {},
           Transform t = {}) {
    Run run = open_run((kGoldens / "inputs" / input).string());
    for (Vec3& p : run.points) p = p * t.scale + t.offset;
    EventLog moved;
    for (const Event& e : run.log.events()) {
        if (const auto* inverted = std::get_if<InvertedFaceEvent>(&e)) {
            InvertedFaceEvent copy = *inverted;
            copy.reference = inverted->reference * t.scale + t.offset;
            moved.on_event(copy);
        } else {
            moved.on_event(e);
        }
    }
    run.log = std::move(moved);
    Replay replay(std::move(run));
    replay.seek(step_of(replay, type, nth));
    ReplayScene scenes(replay);
    options.source = input;
    Camera camera = scenes.camera(kWidth, kHeight);
    Frame frame = scenes.build(options, scenes.space(camera));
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

// The same picture within the goldens' tolerance; on a mismatch both go to render-out/.
void expect_same_picture(const Image& expected, const Image& actual, const std::string& name) {
    ASSERT_EQ(expected.width, actual.width);
    ASSERT_EQ(expected.height, actual.height);
    const ImageDifference d = compare_images(expected, actual, kRule);
    if (d.matches(kRule)) return;
    fs::create_directories(kOut);
    write_png((kOut / (name + ".expected.png")).string(), expected);
    write_png((kOut / (name + ".actual.png")).string(), actual);
    write_png((kOut / (name + ".diff.png")).string(), d.picture);
    ADD_FAILURE() << name << ": " << d.pixels << " pixels (" << d.share * 100 << "%) differ by more than "
                  << kRule.channel_tolerance << " (worst " << d.worst << "); images in " << kOut;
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
    const ImageDifference d = compare_images(expected, actual, kRule);
    if (d.matches(kRule)) return;
    fs::create_directories(kOut);
    const fs::path actual_path = kOut / (name + ".actual.png"), diff_path = kOut / (name + ".diff.png");
    write_png(actual_path.string(), actual);
    write_png(diff_path.string(), d.picture);
    ADD_FAILURE() << name << ": " << d.pixels << " pixels (" << d.share * 100 << "%, allowed "
                  << kRule.max_share * 100 << "%) differ by more than " << kRule.channel_tolerance
                  << " (worst " << d.worst << ")\n  golden drawn by: " << drawn_by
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
    Shot s = shoot("disc150.txt", "edges_created", 4);  // the third cone after the triangle
    EXPECT_EQ(s.dimension, 2);
    golden("flat_disc_new_faces", s);
}

TEST(RenderGolden, SimplexStages) {  // the farthest pair, the line's and the plane's perpendiculars
    Shot s = shoot("ball200.txt", "simplex_search", 1);
    EXPECT_EQ(s.event, "simplex_search");
    golden("simplex_stages", s);
}

TEST(RenderGolden, InvertedFaceTest) {  // `gen inverted`: the reference point, the test, the neighbour
    Shot s = shoot("inverted32.txt", "inverted_face", 1);
    EXPECT_EQ(s.event, "inverted_face");
    golden("inverted_face_test", s);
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
    // The viewer draws a heavy still picture over several frames (Renderer's DrawCall), and
    // `render` every picture in parts (kHeadlessPartSize): every layer cut into parts, each
    // finished before the next, must give exactly the same pixels as one go.
    for (const char* input : {"ball200.txt", "clusters100.txt", "lattice3.txt", "square100.txt"}) {
        Replay replay(open_run((kGoldens / "inputs" / input).string()));
        replay.seek(replay.step_count() / 2);
        ReplayScene scenes(replay);
        const Frame frame = scenes.build({});
        const Camera camera = scenes.camera(kWidth, kHeight);
        const Image whole = renderer().render(frame.scene, frame.overlay, camera, kWidth, kHeight, SIZE_MAX);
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

// ---- scale, offset and zoom ---------------------------------------------------------------------

// An input scaled by 2^k is the same picture, to the pixel: frames are drawn about the camera's
// target in units of its view, which scale alike and exactly. 2^-130 is 7e-40, 2^100 1.3e30.
TEST(RenderScale, ScaledByPowersOfTwoIsTheSamePicture) {
    const Shot one = shoot("ball200.txt", "horizon", 1);
    expect_a_picture(one.image);
    for (int k : {-130, -100, -60, -20, 20, 60, 100}) {
        const Shot s = shoot("ball200.txt", "horizon", 1, {}, {std::ldexp(1.0, k), {}});
        expect_same_picture(one.image, s.image, "ball200_x2^" + std::to_string(k));
        EXPECT_TRUE(s.image.rgba == one.image.rgba) << "2^" << k << ": not the same pixels";
    }
}

// Scaled by powers of ten the coordinates round, by an ulp: the same picture within tolerance.
TEST(RenderScale, ScaledByPowersOfTenIsTheSamePicture) {
    FrameOptions labels;
    labels.face_labels = true;
    const Shot one = shoot("clusters100.txt", "inverted_face", 1, labels);
    for (double s : {1e-30, 1e-12, 1e10, 1e17, 1e19, 1e30})
        expect_same_picture(one.image, shoot("clusters100.txt", "inverted_face", 1, labels, {s, {}}).image,
                            "clusters100_x" + std::to_string(std::lround(std::log10(s))));
}

// Moved 10^15 extents from the origin (and scaled), an input whose coordinates stay exact there
// (the lattice's integers) is the same picture to the pixel; one whose coordinates round there
// by less than a pixel (ball200, 10^6 extents away) within tolerance.
TEST(RenderScale, MovedFarFromTheOriginIsTheSamePicture) {
    FrameOptions labels;
    labels.face_labels = true;
    const Shot one = shoot("lattice3.txt", "merge", 1, labels);
    const Vec3 far{2e15, -2e15, 2e15};  // the lattice is 2 wide: 10^15 extents on each axis
    for (Transform t : {Transform{1, far}, Transform{1, Vec3{-2e15, 6e14, 0}},
                        Transform{0x1p-80, far * 0x1p-80}, Transform{0x1p70, far * 0x1p70}}) {
        const Shot s = shoot("lattice3.txt", "merge", 1, labels, t);
        const std::string name = "lattice3_moved_x" + std::to_string(std::ilogb(t.scale));
        expect_same_picture(one.image, s.image, name);
        EXPECT_TRUE(s.image.rgba == one.image.rgba) << name << ": not the same pixels";
    }
    const Shot ball = shoot("ball200.txt", "final", 0);
    for (double k : {-1.0, 1.0})
        expect_same_picture(ball.image, shoot("ball200.txt", "final", 0, {}, {1, Vec3{2e6, 2e6 * k, -2e6}}).image,
                            "ball200_moved");
}

// The ten near-duplicates 2e-13 wide on a cube's face (face_cluster.txt), focused on and zoomed
// to a view 4e-13 tall: ten sprites apart on the face, no z-fighting with it.
struct ClusterView {
    Replay replay;
    Camera camera;
};
ClusterView zoomed_on_cluster() {
    ClusterView v{Replay(open_run((kGoldens / "inputs" / "face_cluster.txt").string())), {}};
    v.replay.seek(v.replay.step_count() - 1);
    ReplayScene scenes(v.replay);
    v.camera = scenes.camera(kWidth, kHeight);
    const Vec3 p = v.replay.points()[167];  // of points 158-167, the one nearest their middle
    v.camera.target = {p.x, p.y, p.z};
    v.camera.distance = 4e-13 / (2 * std::tan(glm::radians(v.camera.fov) / 2));
    return v;
}

// Connected regions (4-neighbours) of pixels unlike the background, of at least `least` pixels,
// below row `top` (clear of a compact frame's title strip).
std::size_t blobs(const Image& image, std::size_t least, int top) {
    const std::uint8_t* bg = image.pixel(image.width - 1, image.height - 1);
    std::vector<char> seen(static_cast<std::size_t>(image.width) * image.height, 0);
    std::size_t count = 0;
    for (int y0 = top; y0 < image.height; ++y0)
        for (int x0 = 0; x0 < image.width; ++x0) {
            const std::size_t i0 = static_cast<std::size_t>(y0) * image.width + x0;
            if (seen[i0] || std::equal(bg, bg + 3, image.pixel(x0, y0))) continue;
            std::vector<std::pair<int, int>> todo{{x0, y0}};
            seen[i0] = 1;
            std::size_t size = 0;
            while (!todo.empty()) {
                auto [x, y] = todo.back();
                todo.pop_back();
                ++size;
                for (auto [dx, dy] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
                    const int nx = x + dx, ny = y + dy;
                    if (nx < 0 || ny < top || nx >= image.width || ny >= image.height) continue;
                    const std::size_t j = static_cast<std::size_t>(ny) * image.width + nx;
                    if (seen[j] || std::equal(bg, bg + 3, image.pixel(nx, ny))) continue;
                    seen[j] = 1;
                    todo.push_back({nx, ny});
                }
            }
            count += size >= least;
        }
    return count;
}

TEST(RenderGolden, NearDuplicatesZoomedApart) {
    ClusterView v = zoomed_on_cluster();
    ReplayScene scenes(v.replay);
    FrameOptions options;
    options.source = "face_cluster.txt";
    const Frame frame = scenes.build(options, scenes.space(v.camera));
    const Image image = renderer().render(frame.scene, frame.overlay, v.camera, kWidth, kHeight);
    compare_with_golden("near_duplicates_zoomed", image);
    // Without the faces and edges, the points alone: ten sprites apart.
    const Image points_only = [&] {
        FrameOptions o;
        o.faces = o.edges = o.iteration = false;
        const Frame f = scenes.build(o, scenes.space(v.camera));
        return renderer().render(f.scene, OverlayContent{}, v.camera, kWidth, kHeight);
    }();
    EXPECT_EQ(blobs(points_only, 12, 40), 10u) << "ten sprites apart";
}

// Camera values that used to overflow float (or NaN through it) are refused, naming the
// field; those within range draw, also with a label at the target and the eye right by it.
TEST(RenderCamera, ValuesBeyondTheViewLimitsAreRefused) {
    Replay replay(open_run((kGoldens / "inputs" / "ball200.txt").string()));
    replay.seek(step_of(replay, "horizon", 1));
    ReplayScene scenes(replay);
    const std::pair<const char*, const char*> refused[] = {
        {R"({"yaw": 1e39})", "'yaw'"},
        {R"({"distance": 1e39})", "'distance'"},
        {R"({"distance": 1e-40})", "'distance'"},
        {R"({"target": [1e39, 0, 0]})", "'target'"},
        {R"({"shift": [1e39, 0]})", "'shift'"},
        {R"({"orthographic": true, "ortho_height": 1e-40})", "'ortho_height'"},
        {R"({"orthographic": true, "ortho_height": 1e39})", "'ortho_height'"},
        {R"({"orthographic": true, "distance": 1e39})", "'distance'"},
        {R"({"pitch": 1e39})", "'pitch'"},
        {R"({"fov": 1e39})", "'fov'"},
    };
    for (const auto& [json, field] : refused) {
        Camera c = scenes.camera(kWidth, kHeight);
        const std::string e = apply_camera_json(json, c, &scenes.bounds());
        EXPECT_NE(e.find(field), std::string::npos) << json << ": " << e;
    }
    // The extreme point's label at the target, the eye 1e-9 from it: drawn, where it is.
    const Vec3 ep = replay.points()[static_cast<std::size_t>(replay.state().extreme_point()->point)];
    Camera c = scenes.camera(kWidth, kHeight);
    char json[200];
    const glm::dvec3 t = glm::dvec3(ep.x, ep.y, ep.z) - scenes.bounds().centre;
    std::snprintf(json, sizeof json, R"({"target": [%.17g, %.17g, %.17g], "distance": 1e-9})", t.x, t.y, t.z);
    ASSERT_EQ(apply_camera_json(json, c, &scenes.bounds()), "");
    EXPECT_EQ(c.target, glm::dvec3(ep.x, ep.y, ep.z));
    const Frame frame = scenes.build({}, scenes.space(c));
    const Image image = renderer().render(frame.scene, frame.overlay, c, kWidth, kHeight);
    ASSERT_EQ(frame.overlay.labels.size(), 1u);
    // The EP's marker at the view's centre (shifted clear of the caption), its label beside it.
    const int cx = static_cast<int>((c.shift.x + 1) / 2 * kWidth), cy = static_cast<int>((1 - c.shift.y) / 2 * kHeight);
    const std::uint8_t* centre = image.pixel(cx, cy);
    EXPECT_GT(centre[0], 200) << "the extreme point's red marker";
    EXPECT_LT(centre[1], 120);
}

// Labels behind the eye, at it, or before the near plane are not drawn; in front of it they are.
TEST(RenderCamera, LabelsOnlyWhereThePictureShowsThem) {
    Camera c;
    const Sphere scene{{0, 0, 0}, 1};
    const FrameSpace space = frame_space(c, scene);
    const glm::dvec3 eye = c.eye(), toward = -c.axes().out;
    Scene empty;
    empty.space = space;
    auto with_label = [&](glm::dvec3 at) {
        OverlayContent o;
        o.compact = true;
        o.space = space;
        o.labels.push_back({space.local(at), "LABEL", {255, 255, 255, 255}, true});
        return renderer().render(empty, o, c, 320, 200);
    };
    const Image none = with_label(eye - 3.0 * toward);  // behind the eye
    expect_same_picture(none, with_label(eye), "label_at_the_eye");
    EXPECT_TRUE(with_label(eye).rgba == none.rgba) << "at the eye";
    EXPECT_TRUE(with_label(eye + 1e-3 * c.distance * toward).rgba == none.rgba) << "before the near plane";
    EXPECT_FALSE(with_label(c.target).rgba == none.rgba) << "at the target: drawn";
}

// ---- what a frame marks and says (built, not drawn) ---------------------------------------------

Replay replay_of(const std::string& input) { return Replay(open_run((kGoldens / "inputs" / input).string())); }

// The frame of the step after the nth event of `type`, in the default space.
Frame frame_after(Replay& replay, const std::string& type, int nth, FrameOptions options = {}) {
    replay.seek(step_of(replay, type, nth));
    return ReplayScene(replay).build(options);
}

bool has_label(const Frame& frame, const std::string& text) {
    return std::any_of(frame.overlay.labels.begin(), frame.overlay.labels.end(),
                       [&](const Label& l) { return l.text == text; });
}
bool label_contains(const Frame& frame, const std::string& text) {
    return std::any_of(frame.overlay.labels.begin(), frame.overlay.labels.end(),
                       [&](const Label& l) { return l.text.find(text) != std::string::npos; });
}
bool legend_contains(const Frame& frame, const std::string& text) {
    return std::any_of(frame.overlay.legend.begin(), frame.overlay.legend.end(),
                       [&](const LegendEntry& e) { return e.label.find(text) != std::string::npos; });
}

// A point's position in the frame's space, in double.
glm::dvec3 in_frame(const Frame& frame, Vec3 p) {
    return (glm::dvec3(p.x, p.y, p.z) - frame.scene.space.origin) / frame.scene.space.unit;
}
// The top segments that start at `from` (in the frame's space).
std::vector<Segment> segments_from(const Frame& frame, glm::dvec3 from) {
    std::vector<Segment> out;
    for (const Segment& s : frame.scene.top_segments)
        if (glm::length(glm::dvec3(s.a) - from) < 1e-6) out.push_back(s);
    return out;
}
// The first of them whose other end satisfies `fits`, or nothing.
template <class F> std::optional<Segment> segment_from(const Frame& frame, glm::dvec3 from, F fits) {
    for (const Segment& s : segments_from(frame, from))
        if (fits(glm::dvec3(s.b))) return s;
    return std::nullopt;
}
std::optional<Segment> segment_from(const Frame& frame, glm::dvec3 from) {
    return segment_from(frame, from, [](glm::dvec3) { return true; });
}
bool label_starts(const Frame& frame, const std::string& text) {
    return std::any_of(frame.overlay.labels.begin(), frame.overlay.labels.end(),
                       [&](const Label& l) { return l.text.rfind(text, 0) == 0; });
}

// The simplex search's step: the pair joined and labelled with its distance, the third point's
// perpendicular to their line, the fourth's to the plane of the three, the points numbered.
TEST(RenderFrame, SimplexSearchInItsStages) {
    Replay replay = replay_of("ball200.txt");
    const Frame frame = frame_after(replay, "simplex_search", 1);
    const auto& e = std::get<SimplexSearchEvent>(*replay.state().event());
    ASSERT_EQ(e.points.size(), 4u);
    EXPECT_TRUE(has_label(frame, "pair " + number_text(e.pair_distance)));
    EXPECT_TRUE(has_label(frame, "1"));
    EXPECT_TRUE(has_label(frame, "2"));
    EXPECT_TRUE(has_label(frame, "3: " + number_text(e.line_distance) + " off the line"));
    EXPECT_TRUE(has_label(frame, "4: " + number_text(e.plane_distance) + " off the plane"));
    EXPECT_TRUE(legend_contains(frame, "farthest pair"));
    glm::dvec3 p[4];
    for (int i = 0; i < 4; ++i) p[i] = in_frame(frame, replay.points()[static_cast<std::size_t>(e.points[i])]);
    const double unit = frame.scene.space.unit;
    // The pair joined.
    EXPECT_TRUE(segment_from(frame, p[0], [&](glm::dvec3 b) { return glm::length(b - p[1]) < 1e-6; }));
    // The third point's perpendicular: to a foot on the pair's line, at a right angle to it,
    // as long as the event's line distance.
    const glm::dvec3 along = glm::normalize(p[1] - p[0]);
    const auto off_line = segment_from(frame, p[2], [&](glm::dvec3 b) {
        return glm::length(glm::cross(b - p[0], along)) < 1e-5 && std::abs(glm::dot(b - p[2], along)) < 1e-5;
    });
    ASSERT_TRUE(off_line) << "no perpendicular from point 3 to the pair's line";
    EXPECT_NEAR(glm::length(glm::dvec3(off_line->b) - p[2]) * unit, e.line_distance, 1e-5 * e.line_distance);
    // The fourth's: along the normal of the plane of the three, as long as the plane distance.
    const glm::dvec3 n = glm::normalize(glm::cross(p[1] - p[0], p[2] - p[0]));
    const auto off_plane = segment_from(frame, p[3], [&](glm::dvec3 b) {
        return std::abs(glm::dot(b - p[0], n)) < 1e-5 && glm::length(glm::cross(b - p[3], n)) < 1e-5;
    });
    ASSERT_TRUE(off_plane) << "no perpendicular from point 4 to the plane of 1, 2, 3";
    EXPECT_NEAR(glm::length(glm::dvec3(off_plane->b) - p[3]) * unit, e.plane_distance, 1e-5 * e.plane_distance);
    // The next step (the dimension event) has none of it.
    replay.forward();
    const Frame next = ReplayScene(replay).build();
    EXPECT_FALSE(label_contains(next, "off the line"));
    EXPECT_FALSE(legend_contains(next, "farthest pair"));
}

// A 2-D run's search stops at the triangle: three points numbered, the plane's fourth only
// said in the legend (a 2-D input's 3-D search names a point 0 off the plane).
TEST(RenderFrame, TwoDimensionalSimplexSearchStopsAtTheTriangle) {
    Replay replay = replay_of("square100.txt");
    const Frame first = frame_after(replay, "simplex_search", 1);
    EXPECT_TRUE(label_starts(first, "3: "));
    EXPECT_FALSE(label_starts(first, "4"));
    EXPECT_TRUE(legend_contains(first, "no point off the plane of 1, 2, 3"));
    const Frame second = frame_after(replay, "simplex_search", 2);
    EXPECT_TRUE(label_contains(second, "off the line"));
    EXPECT_FALSE(label_starts(second, "4"));
}

// The extreme point's perpendicular to the plane of the face it was measured from, with the
// distance in its label, while that face is live.
TEST(RenderFrame, ExtremePointPerpendicular) {
    Replay replay = replay_of("ball200.txt");
    for (int nth : {1, 5}) {
        SCOPED_TRACE(nth);
        const Frame frame = frame_after(replay, "extreme_point", nth);
        const ExtremePointEvent& ep = *replay.state().extreme_point();
        EXPECT_TRUE(has_label(frame, "EP " + std::to_string(ep.point) + ": " + number_text(ep.distance) +
                                         " above face " + std::to_string(ep.face)));
        const auto perpendicular = segment_from(frame, in_frame(frame, replay.points()[static_cast<std::size_t>(ep.point)]));
        ASSERT_TRUE(perpendicular);
        const Plane plane = replay.state().face_by_id(ep.face).plane;
        const glm::dvec3 foot = glm::dvec3(perpendicular->b) * frame.scene.space.unit + frame.scene.space.origin;
        EXPECT_NEAR(plane.distance({foot.x, foot.y, foot.z}), 0, 1e-6);
        EXPECT_NEAR(glm::length(glm::dvec3(perpendicular->b - perpendicular->a)) * frame.scene.space.unit, ep.distance,
                    1e-5 * ep.distance);
    }
    // At the next steps (visible faces, horizon) the perpendicular stays, the number goes: it
    // was the extreme point step's.
    const Frame horizon = frame_after(replay, "horizon", 1);
    const ExtremePointEvent& first = *replay.state().extreme_point();
    EXPECT_TRUE(has_label(horizon, "EP " + std::to_string(first.point)));
    EXPECT_TRUE(segment_from(horizon, in_frame(horizon, replay.points()[static_cast<std::size_t>(first.point)])));
    // Once the cone has replaced the face, no perpendicular: the label is EP's alone.
    const Frame made = frame_after(replay, "faces_created", 2);
    const ExtremePointEvent& ep = *replay.state().extreme_point();
    ASSERT_FALSE(replay.state().face_live(ep.face));
    EXPECT_TRUE(has_label(made, "EP " + std::to_string(ep.point)));
}

// The inverted-face test: the interior reference point marked, the test that caught the face
// said, the neighbour it goes into outlined and named in the legend.
TEST(RenderFrame, InvertedFaceTestAndNeighbour) {
    Replay replay = replay_of("clusters100.txt");
    const Frame frame = frame_after(replay, "inverted_face", 1);
    const InvertedFaceEvent& inv = *replay.state().inverted_face();
    // The label names the face and the verdict of the test that caught it.
    const std::string face = "face " + std::to_string(inv.face);
    const std::string test = inv.reference_distance >= 0
                                 ? number_text(inv.reference_distance) + " above the plane\nof " + face + ": inverted"
                                 : face + ": area " + number_text(inv.area);
    EXPECT_TRUE(label_contains(frame, test)) << test;
    if (inv.reference_distance < 0) {
        EXPECT_TRUE(label_contains(frame, "not above\nthe tolerance"));
    }
    EXPECT_TRUE(legend_contains(frame, "face " + std::to_string(inv.neighbor) + ", which it goes into"));
    EXPECT_TRUE(legend_contains(frame, "interior reference point"));
    const glm::dvec3 r = in_frame(frame, inv.reference);
    EXPECT_TRUE(std::any_of(frame.scene.top_points.begin(), frame.scene.top_points.end(),
                            [&](const PointSprite& p) { return glm::length(glm::dvec3(p.position) - r) < 1e-6; }));
    EXPECT_TRUE(segment_from(frame, r)) << "the reference point's perpendicular to the face's plane";
    // At the repairing merge the test is no longer shown.
    replay.forward();
    const Frame merged = ReplayScene(replay).build();
    EXPECT_FALSE(label_contains(merged, "reference point"));
}

// Everything a 2-D run's frames say, at every step, is in edge words; its highlighted edges are
// thick segments, never fills (a wedge to the centre is no part of an edge); and the extreme
// point is counted as a vertex only from the step that makes it one.
TEST(RenderFrame, TwoDimensionalRunInEdgeWords) {
    Replay replay = replay_of("square100.txt");
    ReplayScene scenes(replay);
    for (std::size_t k = 0; k < replay.step_count(); ++k) {
        replay.seek(k);
        const Frame f = scenes.build();
        std::vector<std::string> words{f.overlay.title, f.overlay.ramp_title};
        words.insert(words.end(), f.overlay.caption.begin(), f.overlay.caption.end());
        for (const LegendEntry& e : f.overlay.legend) words.push_back(e.label);
        for (const Label& l : f.overlay.labels) words.push_back(l.text);
        for (const std::string& w : words) EXPECT_EQ(w.find("face"), std::string::npos) << "step " << k << ": " << w;
        EXPECT_TRUE(f.scene.top_faces.empty()) << "step " << k << ": a highlight filled";
    }
    const Frame seen = frame_after(replay, "visible_edges", 1);
    ASSERT_GE(seen.overlay.caption.size(), 2u);
    EXPECT_NE(seen.overlay.caption[1].find("1 edge sees the extreme point"), std::string::npos) << seen.overlay.caption[1];
    EXPECT_TRUE(legend_contains(seen, "edges that see EP"));
    EXPECT_FALSE(seen.scene.top_segments.empty());

    // EP is no vertex at its step, nor until its points_moved(vertex) after the new edges.
    const Frame at_ep = frame_after(replay, "extreme_point", 1);
    const int ep = replay.state().extreme_point()->point;
    const std::size_t before = at_ep.vertex_count;
    EXPECT_EQ(before, 3u);  // the triangle
    EXPECT_NE(replay.state().point_status(ep), PointStatus::Vertex);
    EXPECT_TRUE(legend_contains(at_ep, "vertex  3"));
    const Frame made = frame_after(replay, "edges_created", 2);
    EXPECT_EQ(made.vertex_count, before);
    replay.forward();  // its points_moved: EP a vertex
    ASSERT_EQ(replay.state().point_status(ep), PointStatus::Vertex);
    EXPECT_EQ(ReplayScene(replay).build().vertex_count, before + 1);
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
