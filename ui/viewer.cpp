#include "viewer.hpp"

#include <algorithm>
#include <cctype>
#include <cfloat>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>

#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>
#include <imgui_stdlib.h>
#include <nlohmann/json.hpp>

#include "hullscope/gif_animation.hpp"
#include "hullscope/gl_api.hpp"
#include "hullscope/imgui_gl.hpp"
#include "hullscope/output_file.hpp"
#include "hullscope/overlay.hpp"
#include "hullscope/renderer.hpp"
#include "hullscope/replay_scene.hpp"
#include "hullscope/run_diff.hpp"
#include "hullscope/text.hpp"

#include "file_dialog.hpp"
#include "query_tool.hpp"
#include "input_reducer.hpp"
#include "run_export.hpp"
#include "glfw_loader.h"
#include "inspect.hpp"
#include "timeline.hpp"
#include "view_control.hpp"

namespace hullscope::ui {

namespace {

using Clock = std::chrono::steady_clock;

double ms_between(Clock::time_point a, Clock::time_point b) {
    return std::chrono::duration<double, std::milli>(b - a).count();
}


// Median, 95th percentile and maximum of a sample, for the statistics file.
nlohmann::ordered_json summary(std::vector<double> v) {
    if (v.empty()) return {{"count", 0}};
    std::sort(v.begin(), v.end());
    auto at = [&](double q) { return v[std::min(v.size() - 1, static_cast<std::size_t>(q * static_cast<double>(v.size())))]; };
    auto r2 = [](double x) { return std::round(x * 100) / 100; };
    return {{"count", v.size()}, {"median_ms", r2(at(0.5))}, {"p95_ms", r2(at(0.95))}, {"max_ms", r2(v.back())}};
}

// Panel sizes, in pixels.
constexpr float kLeftWidth = 340, kRightWidth = 380, kTimelineHeight = 92, kStatusHeight = 26;

// By PointStatus; removed points (5) are never drawn.
constexpr const char* kStatusNames[] = {"unprocessed", "outside (assigned)", "coplanar", "interior", "vertex", "",
                                        "left outside (vertex limit)"};

// A line of help in the disabled colour, wrapped to the panel.
void hint(const char* text) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyle().Colors[ImGuiCol_TextDisabled]);
    ImGui::TextWrapped("%s", text);
    ImGui::PopStyleColor();
}

// A heading over a group of widgets (ImGui 1.86 has no SeparatorText).
void section(const char* text) {
    ImGui::Spacing();
    ImGui::TextDisabled("%s", text);
    ImGui::Separator();
}

// The event list's colour for a type: the renderer's colour for the marks it makes.
ImVec4 type_color(const Event& e) {
    const Rgba c = event_color(e);
    return ImVec4(c.r / 255.0f, c.g / 255.0f, c.b / 255.0f, 1.0f);
}

struct Viewport {
    float x = 0, y = 0, w = 1, h = 1;  // window pixels, y down
    bool contains(ImVec2 p) const { return p.x >= x && p.y >= y && p.x < x + w && p.y < y + h; }
};

class Viewer {
public:
    explicit Viewer(const ViewerOptions& options) : options_(options) {}
    ViewerResult run();

private:
    // --- the run ---
    void poll_loader();
    void said_unopened(const LoadedRun& loaded, const char* purpose);
    // "Reduce this input" (the Run tab): the predicate chosen, the reduction in the background.
    InputReducer reducer_;
    reduce::PredicateChoice reduce_choice_;
    std::string reducing_name_;  // the run being reduced, for the result's name
    std::string reduce_summary_;  // what the last reduction found, shown while its run is
    void reduce_section();
    void poll_reducer();
    // Comparing (File > Compare with, view --compare): a second run drawn beside the first with
    // the same camera, its step following the first's by the diff's alignment, the first
    // divergence marked in both and stopped at by play.
    RunLoader other_loader_;
    std::optional<LoadedRun> other_;
    std::unique_ptr<ReplayScene> other_scenes_;
    std::optional<RunDiff> diff_;
    std::optional<OffscreenTarget> other_target_;
    Viewport other_view_;
    bool other_dirty_ = true, choosing_compare_ = false;
    void start_compare(const std::string& path);
    void stop_compare();
    void poll_compare();
    void compute_diff();
    void follow_other();
    void draw_other_view(bool moving, int h);
    ExtraMarks divergence_marks(bool b) const;
    void compare_section();
    void install(LoadedRun run);
    void seek(std::size_t step);
    void step_by(int delta);
    void play_frame(double seconds);
    void start_play();  // from the current step; the first frame's time excludes the idle wait
    bool play_fresh_ = false;
    void refresh_checker();
    // --- drawing ---
    void panels();
    void menu_bar();
    void timeline_panel();
    void events_panel();
    void side_panel();
    void inspector_tab();
    void breakpoints_tab();
    void run_tab();
    void query_tab();
    void refresh_query();
    void set_query_from_click(glm::vec2 px, glm::vec2 size);
    glm::dvec3 at_target_depth(glm::vec2 px, glm::vec2 size) const;
    void outside_plot();
    void display_tab();
    void camera_tab();
    void status_bar();
    void progress_overlay();
    void view_input();
    void keys();
    void draw_view();
    // Saving (run_export.hpp): the dialog asks where, then save_to writes what was asked.
    enum class Saving { Trace, Points, Hull, Screenshot, Animation };
    // Pictures out (the Display tab, File > Screenshot): at the size chosen, the animation of
    // the steps chosen at its frame rate.
    int export_size_ = 0;  // 0: render's 1280x720, 1: the view's size, 2: 1920x1080
    int animate_from_ = 0, animate_to_ = 0;
    double animate_fps_ = 4;
    std::pair<int, int> export_pixels() const;
    Image picture(int w, int h);
    Saving saving_ = Saving::Trace;
    std::vector<int> saving_points_;  // Saving::Points: the ids, and what they are, for the notice
    std::string saving_what_;
    double near_tolerances_ = 1;      // the face inspector's "within k tolerances of its plane"
    void ask_save(Saving what, std::vector<int> points = {}, std::string what_text = {});
    void save_to(const std::string& path);
    std::string file_stem() const;
    void update_title();
    void font_filter();
    int font_filter_ = 0;  // the font texture's filter now (0: ImGui's own, linear)
    void fit_camera();
    // Moves the view's target to the selected point or face (F, a double click), in double
    // precision, so that the wheel closes in on it; false when nothing is selected or the
    // target is there already (F then fits the view instead).
    bool focus_selection();
    void open_path(const std::string& path);
    void rerun();

    const ViewerOptions& options_;
    GLFWwindow* window_ = nullptr;
    GlApi gl_;
    std::optional<Renderer> renderer_;
    std::optional<Overlay> overlay_;
    // The 3-D view's targets: single-sampled while it moves (a drag, play, a held key) and
    // thinned to a point budget; the still picture is drawn again in full once the motion
    // stops, multisampled (still_samples_) unless the rasteriser is software. llvmpipe pays
    // 2.5 to 3 times as much for 4x multisampling, and the shaders already smooth the edges
    // of points and lines, so the picture changes little (face outlines, point rims).
    // The still picture has two targets: it is drawn into the one not on screen, and a heavy
    // picture is drawn over several frames (still_calls_, from still_next_ on), each within
    // kStillBudgetMs, and shown once it is whole. One go would take a frame of about 50 ms on
    // a 10^5-point run under llvmpipe; the panels and the copy take about 15 of the 33.
    // still_frames_[i] is the frame drawn into still_targets_[i]: frame_ may be rebuilt (a
    // toggle, a selection) while the old picture stays on screen, and picking must use the
    // frame of the picture shown.
    std::optional<OffscreenTarget> still_targets_[2], moving_target_;
    Frame still_frames_[2];
    std::vector<DrawCall> still_calls_;
    std::size_t still_next_ = 0;
    static constexpr double kStillBudgetMs = 8;
    static constexpr std::size_t kStillPart = 4096;  // primitives a call: about 1-2 ms each
    void draw_still_parts(const Frame& frame, OffscreenTarget& target, int w, int h);
    void draw_overlay(const Frame& frame, int w, int h);
    int still_samples_ = 4;
    OffscreenTarget* shown_target_ = nullptr;
    const Frame* shown_frame_ = nullptr;  // the frame drawn into shown_target_
    bool refine_pending_ = false;
    Clock::time_point last_motion_{};

    RunLoader loader_;
    RunChecker checker_;
    bool checker_applied_ = true;
    std::optional<LoadedRun> run_;   // replay, points, options of the run shown
    std::unique_ptr<ReplayScene> scenes_;
    std::size_t checked_run_ = 0, run_serial_ = 0;

    // Frame and view caches: the scene is rebuilt when the step or the toggles change, the view
    // drawn again when the scene, the camera or the viewport changes.
    FrameOptions frame_options_;
    bool show_overlay_ = true;
    // Two frames of the step: in full, and lighter (fewer points drawn) for a moving view. Each
    // is built when first needed after the step or the toggles change.
    Frame frame_, moving_frame_;
    bool frame_dirty_ = true, view_dirty_ = true, full_stale_ = true, moving_stale_ = true;
    double frame_build_ms_ = 0, view_draw_ms_ = 0;
    std::size_t face_count_ = 0, vertex_count_ = 0;

    Camera camera_;
    Viewport view_;
    bool dragging_ = false;
    bool double_clicked_ = false;  // the press of the left button now down was a double click's second
    bool fit_pending_ = false, camera_option_applied_ = false;

    Player player_;
    Granularity granularity_ = Granularity::Events;
    // Ctrl+Q with a run loaded asks first (Enter quits, Esc stays); Esc alone never quits.
    bool quit_asked_ = false;
    void quit_dialog();
    Breakpoints breaks_;
    // What the background check found broken, at the step it stands for: shown in the
    // Breakpoints tab and, at that step, the inspector; its face and point are selected.
    struct Finding {
        ValidationIssue issue;
        int iteration = 0;
        std::size_t step = 0;
    };
    std::optional<Finding> finding_;
    void show_finding();        // to its step, its point and face selected, the inspector open
    bool open_inspector_ = false;  // select the Inspect tab at the next frame
    std::string stop_reason_;
    bool waiting_for_check_ = false;  // play held at the background check's last iteration
    EventFilter filter_;
    std::optional<EventFilter> applied_filter_;
    std::vector<std::uint32_t> filtered_;
    bool follow_ = true, scroll_to_current_ = true;

    int selected_point_ = -1, selected_face_ = -1;
    std::optional<PointReport> point_report_;
    std::optional<FaceReport> face_report_;
    std::size_t report_step_ = static_cast<std::size_t>(-1);
    // Selects a point or a face (-1: neither) for the inspector and the picture's highlight.
    void select(int point, int face) {
        selected_point_ = point, selected_face_ = face;
        report_step_ = static_cast<std::size_t>(-1);
        frame_dirty_ = true;
    }
    int pick_point_input_ = 0, pick_face_input_ = 0;
    bool full_precision_ = false;  // the inspector's numbers at 17 significant digits

    RunRequest settings_;  // the Run tab's edits
    OutsideCurve outside_curve_;  // of the run shown (the Run tab's plot)
    // The Query tab: while it is open a click in the view asks about the point or the ray
    // under the cursor, and the answer is drawn; recomputed when the step or the question changes.
    bool query_open_ = false;
    QueryInput query_input_;
    QueryAnswer query_answer_;
    std::size_t query_step_ = static_cast<std::size_t>(-1);
    std::size_t query_serial_ = static_cast<std::size_t>(-1);
    bool query_changed_ = true;
    std::optional<glm::vec2> ray_drag_from_;  // Shift+drag in the view, ray mode: where it began
    std::string camera_text_;
    std::string message_;  // the last error or notice, shown in the status bar and a banner
    bool message_is_error_ = false;
    // The status bar's message, shown for a while (errors in red).
    void notify(std::string text, bool error) {
        message_ = std::move(text), message_is_error_ = error, message_at_ = Clock::now();
    }
    Clock::time_point message_at_{};
    bool message_shown() const {
        return !message_.empty() && std::chrono::duration<double>(Clock::now() - message_at_).count() < 30;
    }
    // Why the run asked for on the command line could not be opened, while no run is shown.
    std::string first_error_;
    FileDialog file_dialog_;
    std::string title_;
    std::vector<std::string> dropped_;

    // Statistics for --stats.
    std::vector<double> frame_ms_, idle_ms_, moving_redraw_ms_, still_redraw_ms_, key_to_frame_ms_, scene_ms_;
    enum class Redraw { None, Moving, Still } redraw_ = Redraw::None;  // what the last draw_view() did
    // The fixed panels draw no background (ImGuiWindowFlags_NoBackground): the window is
    // cleared to the colour theirs made over it. Their textured, blended quads over most of a
    // 1400x860 window took llvmpipe about 2.5 ms a frame, of the 6 ms ImGui's drawing took.
    ImVec4 panel_background_;
    std::optional<Clock::time_point> key_at_;
    double last_frame_ms_ = 0;
    int add_point_ = 0, add_face_ = 0, add_iteration_ = 1;

    // Keys: ImGui 1.86 reads keys as held down at each new frame, so a press and release within
    // one (slow, software-rendered) frame would be lost. Presses are queued for our shortcuts,
    // and a release in the frame of its press reaches ImGui only at the next frame.
    struct KeyPress {
        int key, mods;
    };
    std::vector<KeyPress> key_queue_;
    std::vector<int> pressed_this_frame_;
    struct Release {
        int key, scancode, mods;
    };
    std::vector<Release> deferred_releases_;
    void begin_input_frame();

    friend void drop_callback(GLFWwindow*, int, const char**);
    friend void key_callback(GLFWwindow*, int, int, int, int);
};

void key_callback(GLFWwindow* window, int key, int scancode, int action, int mods) {
    auto* v = static_cast<Viewer*>(glfwGetWindowUserPointer(window));
    auto& pressed = v->pressed_this_frame_;
    if (action == GLFW_RELEASE && std::find(pressed.begin(), pressed.end(), key) != pressed.end()) {
        v->deferred_releases_.push_back({key, scancode, mods});
        return;
    }
    if (action == GLFW_PRESS) pressed.push_back(key);
    if (action != GLFW_RELEASE) v->key_queue_.push_back({key, mods});
    ImGui_ImplGlfw_KeyCallback(window, key, scancode, action, mods);
}

void Viewer::begin_input_frame() {
    pressed_this_frame_.clear();
    for (const Release& r : std::exchange(deferred_releases_, {}))
        ImGui_ImplGlfw_KeyCallback(window_, r.key, r.scancode, GLFW_RELEASE, r.mods);
}

void drop_callback(GLFWwindow* window, int count, const char** paths) {
    auto* v = static_cast<Viewer*>(glfwGetWindowUserPointer(window));
    for (int i = 0; i < count; ++i) v->dropped_.emplace_back(paths[i]);
}

std::string glfw_error;
void glfw_error_callback(int, const char* description) { glfw_error = description ? description : ""; }

ViewerResult Viewer::run() {
    if (std::string why; !load_glfw(&why)) {
        std::cerr << "hullscope view: no window library: " << why
                  << "; use `hullscope render FILE --out shot.png` to draw steps without one\n";
        return ViewerResult::NoDisplay;
    }
    glfwSetErrorCallback(glfw_error_callback);
    auto no_display = [&] {
        std::cerr << "hullscope view: no display to open a window on (" << (glfw_error.empty() ? "GLFW failed" : glfw_error)
                  << "); use `hullscope render FILE --out shot.png` to draw steps without one\n";
        return ViewerResult::NoDisplay;
    };
    if (!glfwInit()) return no_display();
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    glfwWindowHint(GLFW_SAMPLES, 0);  // the 3-D view has its own multisampled target
    window_ = glfwCreateWindow(options_.width, options_.height, "hullscope", nullptr, nullptr);
    if (!window_) {
        glfwTerminate();
        return no_display();
    }
    glfwMakeContextCurrent(window_);
    glfwSwapInterval(1);
    glfwSetWindowUserPointer(window_, this);
    glfwSetDropCallback(window_, drop_callback);
    ViewerResult result = ViewerResult::Closed;
    try {
        std::string missing;
        if (!load_gl_api(gl_, reinterpret_cast<GlGetProcAddress>(glfwGetProcAddress), &missing))
            throw RenderError("the window's OpenGL lacks " + missing);
        renderer_.emplace(gl_);
        overlay_.emplace(gl_);
        still_samples_ = options_.samples >= 0 ? options_.samples : is_software_renderer(gl_renderer_string(gl_)) ? 0 : 4;

        IMGUI_CHECKVERSION();
        ImGuiContext* context = ImGui::CreateContext();
        ImGui::SetCurrentContext(context);
        ImGuiIO& io = ImGui::GetIO();
        io.IniFilename = nullptr;  // the layout is fixed; nothing to save beside the user's files
        std::span<const unsigned char> font = overlay_font();
        if (!font.empty()) {
            ImFontConfig config;
            config.FontDataOwnedByAtlas = false;
            config.OversampleH = config.OversampleV = 1;
            config.PixelSnapH = true;
            io.Fonts->AddFontFromMemoryTTF(const_cast<unsigned char*>(font.data()), static_cast<int>(font.size()),
                                           15.0f, &config);
        }
        ImGui::StyleColorsDark();
        ImGuiStyle& style = ImGui::GetStyle();
        style.WindowRounding = 0, style.FrameRounding = 3, style.WindowBorderSize = 0;
        {
            const ImVec4 bg = style.Colors[ImGuiCol_WindowBg];
            const ImVec4 under(0.06f, 0.07f, 0.09f, 1.0f);
            auto over = [&](float a, float b) { return a * bg.w + b * (1 - bg.w); };
            panel_background_ = ImVec4(over(bg.x, under.x), over(bg.y, under.y), over(bg.z, under.z), 1.0f);
        }
        // Our callbacks, forwarding to ImGui's (the key callback with the deferral above).
        ImGui_ImplGlfw_InitForOpenGL(window_, false);
        glfwSetKeyCallback(window_, key_callback);
        glfwSetCharCallback(window_, ImGui_ImplGlfw_CharCallback);
        glfwSetMouseButtonCallback(window_, ImGui_ImplGlfw_MouseButtonCallback);
        glfwSetScrollCallback(window_, ImGui_ImplGlfw_ScrollCallback);
        glfwSetWindowFocusCallback(window_, ImGui_ImplGlfw_WindowFocusCallback);
        glfwSetCursorEnterCallback(window_, ImGui_ImplGlfw_CursorEnterCallback);
        set_imgui_gl_api(gl_);
        ImGui_ImplOpenGL3_Init("#version 330 core");
        ImGui_ImplOpenGL3_CreateDeviceObjects();  // the font texture, for font_filter()

        breaks_ = options_.breaks;
        granularity_ = options_.granularity;
        player_.set_speed(options_.speed);
        settings_ = options_.run;
        loader_.start(options_.run);
        if (!options_.compare_path.empty()) start_compare(options_.compare_path);

        const Clock::time_point started = Clock::now();
        Clock::time_point last = started;
        bool quit_planned = false;
        while (!glfwWindowShouldClose(window_)) {
            // Sleep while nothing moves; wake for input, play, a build under way, or a message.
            const bool busy = player_.playing() || loader_.busy() || checker_.busy() || reducer_.busy() || other_loader_.busy() || !checker_applied_ ||
                              frame_dirty_ || view_dirty_ || refine_pending_ || !still_calls_.empty() ||
                              options_.quit_after > 0;
            begin_input_frame();
            if (busy) glfwPollEvents();
            else glfwWaitEventsTimeout(0.25);
            const Clock::time_point t0 = Clock::now();
            const double dt = std::chrono::duration<double>(t0 - last).count();
            last = t0;
            if (options_.quit_after > 0 && std::chrono::duration<double>(t0 - started).count() > options_.quit_after &&
                !quit_planned) {
                quit_planned = true;
                glfwSetWindowShouldClose(window_, GLFW_TRUE);
            }
            for (std::string path : std::exchange(dropped_, {})) open_path(path);
            poll_loader();
            poll_reducer();
            poll_compare();
            follow_other();
            refresh_checker();

            ImGui_ImplOpenGL3_NewFrame();
            ImGui_ImplGlfw_NewFrame();
            font_filter();
            ImGui::NewFrame();
            keys();
            if (run_) play_frame(dt);
            panels();
            view_input();
            ImGui::Render();

            int fw = 0, fh = 0;
            glfwGetFramebufferSize(window_, &fw, &fh);
            gl_.BindFramebuffer(GL_FRAMEBUFFER, 0);
            gl_.Viewport(0, 0, fw, fh);
            gl_.ClearColor(panel_background_.x, panel_background_.y, panel_background_.z, 1.0f);
            gl_.Clear(GL_COLOR_BUFFER_BIT);
            draw_view();
            gl_.BindFramebuffer(GL_FRAMEBUFFER, 0);
            gl_.Viewport(0, 0, fw, fh);
            ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
            glfwSwapBuffers(window_);
            const Clock::time_point t1 = Clock::now();
            last_frame_ms_ = ms_between(t0, t1);
            frame_ms_.push_back(last_frame_ms_);
            (redraw_ == Redraw::None ? idle_ms_ : redraw_ == Redraw::Moving ? moving_redraw_ms_ : still_redraw_ms_)
                .push_back(last_frame_ms_);
            if (key_at_) key_to_frame_ms_.push_back(ms_between(*key_at_, t1)), key_at_.reset();
            update_title();
        }

        ImGui_ImplOpenGL3_Shutdown();
        ImGui_ImplGlfw_Shutdown();
        ImGui::DestroyContext(context);
    } catch (const std::exception& e) {
        std::cerr << "hullscope view: " << e.what() << '\n';
        result = ViewerResult::Failed;
    }
    if (!options_.stats_path.empty()) {
        nlohmann::ordered_json j = {{"run", run_ ? run_->request.name() : ""},
                                    {"points", run_ && run_->replay ? run_->replay->points().size() : 0},
                                    {"step", run_ && run_->replay ? run_->replay->step() : 0},
                                    {"renderer", renderer_ ? gl_renderer_string(gl_) : ""},
                                    {"view", {static_cast<int>(view_.w), static_cast<int>(view_.h)}},
                                    {"still_samples", still_samples_},
                                    {"frames", summary(frame_ms_)},
                                    {"idle_frames", summary(idle_ms_)},
                                    {"moving_redraws", summary(moving_redraw_ms_)},
                                    {"still_redraws", summary(still_redraw_ms_)},
                                    {"scene_builds", summary(scene_ms_)},
                                    {"key_to_frame", summary(key_to_frame_ms_)}};
        try {
            OutputFile out(options_.stats_path);
            out.write(j.dump(2) + '\n');
            out.commit();
        } catch (const WriteError& e) {
            std::cerr << "hullscope view: " << e.what() << '\n';
            result = ViewerResult::Failed;
        }
    }
    shown_target_ = nullptr;
    shown_frame_ = nullptr;
    other_target_.reset();  // GL objects: before the context goes
    for (auto& t : still_targets_) t.reset();
    moving_target_.reset();
    still_calls_.clear();
    for (Frame& f : still_frames_) f = Frame{};
    overlay_.reset();
    renderer_.reset();
    glfwDestroyWindow(window_);
    glfwTerminate();
    if (result == ViewerResult::Closed && !run_ && !first_error_.empty()) result = ViewerResult::NoRun;
    return result;
}

// ---------------------------------------------------------------------------------------------
// The run

// A run that could not be made, said in the window and on standard error.
void Viewer::said_unopened(const LoadedRun& loaded, const char* purpose) {
    notify("could not open " + loaded.request.name() + purpose + ": " + loaded.error, true);
    std::cerr << "hullscope view: " << message_ << '\n';
}

void Viewer::poll_loader() {
    std::optional<LoadedRun> loaded = loader_.take();
    if (!loaded) return;
    if (!loaded->error.empty()) {
        // The run shown stays as it was.
        said_unopened(*loaded, "");
        if (!run_) first_error_ = message_;
        return;
    }
    install(std::move(*loaded));
    if (other_) compute_diff();
}

void Viewer::install(LoadedRun loaded) {
    const bool same_source = run_ && run_->request.source == loaded.request.source &&
                             run_->request.path == loaded.request.path && run_->request.kind == loaded.request.kind &&
                             run_->request.label == loaded.request.label;
    const bool first = !run_;
    run_ = std::move(loaded);
    first_error_.clear();
    ++run_serial_;
    scenes_ = std::make_unique<ReplayScene>(*run_->replay);
    Replay& replay = *run_->replay;
    outside_curve_ = outside_curve(replay);
    frame_options_.source = run_->request.name();
    if (selected_point_ >= 0 && static_cast<std::size_t>(selected_point_) >= replay.points().size()) selected_point_ = -1;
    if (!same_source) selected_point_ = selected_face_ = -1;
    applied_filter_.reset();
    notify("opened " + run_->request.name() + ": " + std::to_string(replay.points().size()) + " points, " +
               std::to_string(replay.step_count() - 1) + " events in " + number_text(run_->seconds) + " s",
           false);
    settings_ = run_->request;
    stop_reason_.clear();
    point_report_.reset(), face_report_.reset();
    report_step_ = static_cast<std::size_t>(-1);
    if (run_->from_trace && !run_->request.rebuild) settings_.tolerance = run_->options.tolerance;

    // Where to stand: the step asked for, the step kept across a re-run, or the first horizon.
    std::size_t step = step_after_event(replay.log(), "horizon", 1).value_or(0);
    if (first && options_.step) step = *options_.step;
    else if (same_source) step = run_->request.keep_step;
    replay.seek(std::min(step, replay.step_count() - 1));
    if (!same_source) fit_pending_ = true;  // once the view's size is known
    breaks_.invalid_step.reset();
    finding_.reset();
    checker_applied_ = true;  // refresh_checker() starts a check of this run when one is wanted
    frame_dirty_ = view_dirty_ = true;
    scroll_to_current_ = true;
    if (first && options_.play) start_play();
}

void Viewer::refresh_checker() {
    if (!run_) return;
    if (breaks_.invalid && checked_run_ != run_serial_) {
        const std::span<const Vec3> points = run_->replay->points();
        checker_.start(std::vector<Vec3>(points.begin(), points.end()), run_->options);
        checker_applied_ = false;
        checked_run_ = run_serial_;
    }
    if (checker_applied_ || checker_.busy()) return;
    std::string detail;
    if (std::optional<int> broken = checker_.result(&detail)) {
        if (*broken >= 0) {
            breaks_.invalid_step = step_after_iteration(*run_->replay, *broken);
            if (std::optional<ValidationIssue> issue = checker_.finding())
                finding_ = Finding{std::move(*issue), *broken, *breaks_.invalid_step};
            notify("the validator found a broken invariant after iteration " + std::to_string(*broken) + " (step " +
                       std::to_string(*breaks_.invalid_step) + "): " + detail,
                   true);
        }
        checker_applied_ = true;
    }
}

void Viewer::seek(std::size_t step) {
    if (!run_) return;
    Replay& replay = *run_->replay;
    step = std::min(step, replay.step_count() - 1);
    if (step == replay.step()) return;
    if (step == replay.step() + 1) replay.forward();
    else if (step + 1 == replay.step()) replay.back();
    else replay.seek(step);
    frame_dirty_ = true;
    scroll_to_current_ = follow_;
}

// One unit of the granularity on or back.
void Viewer::step_by(int delta) {
    if (!run_) return;
    seek(step_by_granularity(*run_->replay, run_->replay->step(), granularity_, delta < 0 ? -1 : +1));
}

void Viewer::start_play() {
    player_.play();
    play_fresh_ = true;
    stop_reason_.clear();
}

void Viewer::play_frame(double seconds) {
    if (!player_.playing()) return;
    if (play_fresh_) seconds = std::min(seconds, 1.0 / 60), play_fresh_ = false;
    Replay& replay = *run_->replay;
    for (std::size_t n = player_.advance(seconds); n > 0; --n) {
        if (replay.step() + 1 >= replay.step_count()) {
            player_.pause();
            stop_reason_ = "the end of the run";
            return;
        }
        // With a breakpoint on a broken invariant, play keeps behind the background check:
        // into an iteration only once it is checked (done: once the whole check is).
        if (breaks_.invalid && !checker_applied_ && !checked_far_enough(replay, checker_.checked())) {
            waiting_for_check_ = true;
            return;
        }
        waiting_for_check_ = false;
        // One unit of the granularity, but no farther than a breakpoint or the divergence on
        // the way.
        const std::size_t from = replay.step();
        std::size_t to = step_by_granularity(replay, from, granularity_, +1);
        if (const auto hit = breaks_.next_hit(replay, from, to)) to = std::min(to, *hit);
        if (diff_ && diff_->divergence && diff_->divergence->step_a > from) to = std::min(to, diff_->divergence->step_a);
        seek(to);
        if (diff_ && diff_->divergence && replay.step() == diff_->divergence->step_a) {
            player_.pause();
            stop_reason_ = "the runs part here (" + diff_->divergence->what + ")";
            notify("stopped at step " + std::to_string(replay.step()) + ": " + diff_->divergence->detail, false);
            return;
        }
        if (std::string why = breaks_.hit(replay, replay.step()); !why.empty()) {
            player_.pause();
            stop_reason_ = "breakpoint: " + why;
            notify("stopped at step " + std::to_string(replay.step()) + ", " + stop_reason_, false);
            if (finding_ && finding_->step == replay.step()) show_finding();
            return;
        }
    }
}

RunRequest file_request(const std::string& path) {
    RunRequest r;
    r.source = RunRequest::Source::File;
    r.path = path;
    return r;
}

void Viewer::open_path(const std::string& path) { loader_.start(file_request(path)); }

void Viewer::rerun() {
    RunRequest r = settings_;
    r.keep_step = run_ ? run_->replay->step() : 0;
    // A trace shown with another tolerance than it was recorded with is built again.
    if (run_ && run_->from_trace && r.source == RunRequest::Source::File) r.rebuild = r.tolerance != run_->options.tolerance || r.rebuild;
    loader_.start(r);
}

void Viewer::fit_camera() {
    if (!scenes_) return;
    camera_ = scenes_->camera(std::max(16, static_cast<int>(view_.w)), std::max(16, static_cast<int>(view_.h)),
                              !show_overlay_);
    view_dirty_ = true;
}

bool Viewer::focus_selection() {
    if (!run_ || !scenes_) return false;
    const std::optional<glm::dvec3> at =
        selection_position(run_->replay->state(), run_->replay->points(), selected_point_, selected_face_);
    if (!at || *at == camera_.target) return false;
    focus(camera_, *at, scenes_->bounds());
    view_dirty_ = true;
    last_motion_ = Clock::now();
    return true;
}

// ---------------------------------------------------------------------------------------------
// Input

void Viewer::keys() {
    const std::vector<KeyPress> presses = std::exchange(key_queue_, {});
    ImGuiIO& io = ImGui::GetIO();
    if (file_dialog_.shown()) return;  // its own keys
    for (const KeyPress& k : presses) {
        const bool ctrl = (k.mods & GLFW_MOD_CONTROL) != 0;
        if (quit_asked_) {  // the question's keys only
            if (k.key == GLFW_KEY_ENTER || k.key == GLFW_KEY_KP_ENTER) glfwSetWindowShouldClose(window_, GLFW_TRUE);
            if (k.key == GLFW_KEY_ESCAPE || k.key == GLFW_KEY_ENTER || k.key == GLFW_KEY_KP_ENTER) quit_asked_ = false;
            continue;
        }
        if (ctrl && k.key == GLFW_KEY_Q) {
            if (run_) quit_asked_ = true;
            else glfwSetWindowShouldClose(window_, GLFW_TRUE);
            continue;
        }
        // Typing in a field: only a presenter's clicker (PageUp, PageDown) still steps.
        const bool clicker = k.key == GLFW_KEY_PAGE_UP || k.key == GLFW_KEY_PAGE_DOWN;
        if (io.WantTextInput && !clicker) continue;
        if (ctrl && k.key == GLFW_KEY_O) choosing_compare_ = false, file_dialog_.open();
        if (ctrl && k.key == GLFW_KEY_S && run_) ask_save(Saving::Trace);
        if (ctrl && k.key == GLFW_KEY_E && run_) ask_save(Saving::Hull);
        if (!run_ || ctrl) continue;
        const Replay& replay = *run_->replay;
        const std::size_t before = replay.step();
        switch (k.key) {
            case GLFW_KEY_SPACE:
                if (player_.playing()) player_.pause();
                else if (replay.step() + 1 < replay.step_count()) start_play();
                break;
            case GLFW_KEY_RIGHT:
            case GLFW_KEY_PAGE_DOWN: player_.pause(), step_by(+1); break;
            case GLFW_KEY_LEFT:
            case GLFW_KEY_PAGE_UP: player_.pause(), step_by(-1); break;
            case GLFW_KEY_G:  // the next granularity: events, decisions, iterations
                granularity_ = static_cast<Granularity>((static_cast<int>(granularity_) + 1) % 3);
                notify(std::string("stepping by ") + kGranularityNames[static_cast<int>(granularity_)], false);
                break;
            case GLFW_KEY_UP: player_.pause(), seek(next_iteration_step(replay, replay.step())); break;
            case GLFW_KEY_DOWN: player_.pause(), seek(previous_iteration_step(replay, replay.step())); break;
            case GLFW_KEY_HOME: player_.pause(), seek(0); break;
            case GLFW_KEY_END: player_.pause(), seek(replay.step_count() - 1); break;
            case GLFW_KEY_F:
                if (!focus_selection()) fit_camera();
                break;
            default: break;
        }
        if (replay.step() != before) key_at_ = last_motion_ = Clock::now();
    }
}

void Viewer::view_input() {
    if (!run_) return;
    ImGuiIO& io = ImGui::GetIO();
    const ImVec2 mouse = io.MousePos;
    const bool over = view_.contains(mouse) && !io.WantCaptureMouse;
    const glm::vec2 px(mouse.x - view_.x, mouse.y - view_.y), size(view_.w, view_.h);
    if (over && io.MouseWheel != 0 && scenes_) {
        zoom(camera_, io.MouseWheel, px, size, scenes_->bounds());
        view_dirty_ = true;
        last_motion_ = Clock::now();
    }
    for (int b = 0; b < 3; ++b)
        if (over && ImGui::IsMouseClicked(b)) dragging_ = true;
    if (over && ImGui::IsMouseClicked(0)) double_clicked_ = ImGui::IsMouseDoubleClicked(0);
    // The query tool's ray, dragged out on the view: from the press to the cursor, at the
    // target's depth; the camera stays.
    if (over && query_open_ && query_input_.ray && io.KeyShift && ImGui::IsMouseClicked(0)) ray_drag_from_ = px;
    if (ray_drag_from_) {
        const glm::dvec3 a = at_target_depth(*ray_drag_from_, size), b = at_target_depth(px, size);
        if (b != a) {
            const glm::dvec3 d = glm::normalize(b - a);
            query_input_.origin = {a.x, a.y, a.z};
            query_input_.direction = {d.x, d.y, d.z};
            query_changed_ = true;
        }
        if (!ImGui::IsMouseDown(0)) ray_drag_from_.reset(), dragging_ = false;
        return;
    }
    if (dragging_) {
        const glm::vec2 d(io.MouseDelta.x, io.MouseDelta.y);
        if (d != glm::vec2(0)) {
            if (ImGui::IsMouseDown(0) && run_->replay->state().dimension() == 3) orbit(camera_, d), view_dirty_ = true;
            else if ((ImGui::IsMouseDown(1) || ImGui::IsMouseDown(2) || ImGui::IsMouseDown(0)) && scenes_)
                pan(camera_, d, view_.h, scenes_->bounds()), view_dirty_ = true;
        }
        if (ImGui::IsMouseReleased(0)) {
            // A click, not a drag (the farthest the mouse went while down): pick.
            if (io.MouseDragMaxDistanceSqr[0] < 16 && scenes_) {
                // Only the points the picture shows can be picked (not those hidden by a
                // toggle or left out past the point budget).
                const std::vector<char> none;
                const std::vector<char>& pickable = shown_frame_ ? shown_frame_->drawn_points : none;
                const std::span<const Vec3> points = run_->replay->points();
                const int p = query_open_ ? -1 : pick_point(points, camera_, px, size, 8.0f, pickable);
                if (query_open_) set_query_from_click(px, size);
                else if (p >= 0) select(p, -1);
                else select(-1, pick_face(run_->replay->state(), points, camera_, px, size));
                // The second click of a double click: look at what it picked.
                if (double_clicked_) focus_selection();
            }
        }
        if (!ImGui::IsMouseDown(0) && !ImGui::IsMouseDown(1) && !ImGui::IsMouseDown(2)) dragging_ = false;
    }
}

// ---------------------------------------------------------------------------------------------
// Panels

void Viewer::panels() {
    const ImGuiViewport* vp = ImGui::GetMainViewport();
    const float menu_h = ImGui::GetFrameHeight();
    menu_bar();
    view_ = {kLeftWidth, menu_h, std::max(64.0f, vp->Size.x - kLeftWidth - kRightWidth),
             std::max(64.0f, vp->Size.y - menu_h - kTimelineHeight - kStatusHeight)};
    const float centre_w = view_.w;  // the timeline's, under both views when comparing
    if (other_) {
        const float half = std::floor((view_.w - 4) / 2);
        other_view_ = {view_.x + half + 4, view_.y, view_.w - half - 4, view_.h};
        view_.w = half;
    }
    const ImGuiWindowFlags fixed = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                                   ImGuiWindowFlags_NoBringToFrontOnFocus | ImGuiWindowFlags_NoSavedSettings |
                                   ImGuiWindowFlags_NoBackground;  // the window is cleared to it
    ImGui::SetNextWindowPos(ImVec2(0, menu_h));
    ImGui::SetNextWindowSize(ImVec2(kLeftWidth, vp->Size.y - menu_h - kStatusHeight));
    if (ImGui::Begin("Events", nullptr, fixed)) events_panel();
    ImGui::End();
    ImGui::SetNextWindowPos(ImVec2(vp->Size.x - kRightWidth, menu_h));
    ImGui::SetNextWindowSize(ImVec2(kRightWidth, vp->Size.y - menu_h - kStatusHeight));
    if (ImGui::Begin("##side", nullptr, fixed | ImGuiWindowFlags_NoTitleBar)) side_panel();
    ImGui::End();
    ImGui::SetNextWindowPos(ImVec2(kLeftWidth, vp->Size.y - kStatusHeight - kTimelineHeight));
    ImGui::SetNextWindowSize(ImVec2(centre_w, kTimelineHeight));
    if (ImGui::Begin("Timeline", nullptr, fixed | ImGuiWindowFlags_NoTitleBar)) timeline_panel();
    ImGui::End();
    ImGui::SetNextWindowPos(ImVec2(0, vp->Size.y - kStatusHeight));
    ImGui::SetNextWindowSize(ImVec2(vp->Size.x, kStatusHeight));
    ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(8, 4));
    if (ImGui::Begin("##status", nullptr, fixed | ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoScrollbar))
        status_bar();
    ImGui::End();
    ImGui::PopStyleVar();
    progress_overlay();
    quit_dialog();
    if (std::optional<std::string> path = file_dialog_.draw()) {
        if (file_dialog_.saving()) save_to(*path);
        else if (choosing_compare_) start_compare(*path);
        else open_path(*path);
    }
}

void Viewer::menu_bar() {
    if (!ImGui::BeginMainMenuBar()) return;
    if (ImGui::BeginMenu("File")) {
        if (ImGui::MenuItem("Open...", "Ctrl+O")) choosing_compare_ = false, file_dialog_.open();
        if (ImGui::MenuItem("Compare with a run...", nullptr, false, run_.has_value()))
            choosing_compare_ = true, file_dialog_.open();
        if (ImGui::MenuItem("Stop comparing", nullptr, false, other_.has_value())) stop_compare();
        if (ImGui::MenuItem("Open the demo")) {
            RunRequest r;
            loader_.start(r);
        }
        if (ImGui::MenuItem("Screenshot...", nullptr, false, run_.has_value())) ask_save(Saving::Screenshot);
        ImGui::Separator();
        if (ImGui::MenuItem("Save the run as a trace...", "Ctrl+S", false, run_.has_value())) ask_save(Saving::Trace);
        if (ImGui::MenuItem("Save the points...", nullptr, false, run_.has_value()))
            ask_save(Saving::Points, chosen_points(*run_->replay, PointChoice::All), "all the points");
        if (ImGui::MenuItem("Save the hull at this step...", "Ctrl+E", false, run_.has_value())) ask_save(Saving::Hull);
        ImGui::Separator();
        if (ImGui::MenuItem("Quit", "Ctrl+Q")) {
            if (run_) quit_asked_ = true;
            else glfwSetWindowShouldClose(window_, GLFW_TRUE);
        }
        ImGui::EndMenu();
    }
    if (ImGui::BeginMenu("View")) {
        if (ImGui::MenuItem("Fit to the points")) fit_camera();
        if (ImGui::MenuItem("Focus on the selection", "F", false, selected_point_ >= 0 || selected_face_ >= 0))
            focus_selection();
        if (ImGui::MenuItem("Orthographic", nullptr, camera_.orthographic)) {
            camera_.orthographic = !camera_.orthographic, view_dirty_ = true;
            if (scenes_) clamp_view(camera_, scenes_->bounds(), view_limits(scenes_->bounds()));
        }
        if (ImGui::MenuItem("Caption and legend", nullptr, show_overlay_)) show_overlay_ = !show_overlay_, view_dirty_ = true;
        ImGui::EndMenu();
    }
    if (ImGui::BeginMenu("Help")) {
        ImGui::TextUnformatted(
            "Space      play / pause (stops at breakpoints)\n"
            "Right, PageDown   one step on (PageDown also while typing: a clicker)\n"
            "Left, PageUp      one step back\n"
            "G          step by events / decisions / iterations\n"
            "Up / Down  next / previous iteration\n"
            "Home / End the first / last step\n"
            "F          focus on the selection (again, or none: fit the view)\n"
            "Ctrl+O     open a file (or drop one on the window)\n"
            "Ctrl+S     save the run as a trace\n"
            "Ctrl+E     save the hull at this step (.off, .obj, .json, .hull)\n"
            "Ctrl+Q     quit (asks when a run is shown; Esc only closes dialogs)\n\n"
            "Left drag: orbit   right or middle drag: pan   wheel: zoom at the cursor\n"
            "Click a point or a face to inspect it; double-click to focus on it.");
        ImGui::EndMenu();
    }
    ImGui::EndMainMenuBar();
}

void Viewer::timeline_panel() {
    if (!run_) {
        if (loader_.busy() || first_error_.empty()) {
            ImGui::TextDisabled("building the first run...");
        } else {  // kept until a run opens: the status bar's notice fades
            ImGui::PushTextWrapPos(0);
            ImGui::TextColored(ImVec4(1.0f, 0.42f, 0.42f, 1.0f), "%s", first_error_.c_str());
            ImGui::PopTextWrapPos();
            ImGui::TextDisabled("Open another: File > Open (Ctrl+O), or drop a file on the window.");
        }
        return;
    }
    Replay& replay = *run_->replay;
    const std::size_t last = replay.step_count() - 1;
    auto button = [](const char* label, const char* tip) {
        const bool b = ImGui::Button(label, ImVec2(label[0] == 'P' ? 56.0f : 34.0f, 0));
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", tip);
        ImGui::SameLine();
        return b;
    };
    if (button("|<", "the first step (Home)")) player_.pause(), seek(0);
    if (button("<<", "the previous iteration (Down)")) player_.pause(), seek(previous_iteration_step(replay, replay.step()));
    if (button("<", "one step back (Left)")) player_.pause(), step_by(-1);
    if (button(player_.playing() ? "Pause" : "Play", "play / pause (Space)")) {
        if (player_.playing()) player_.pause();
        else start_play();
    }
    if (button(">", "one step on (Right)")) player_.pause(), step_by(+1);
    if (button(">>", "the next iteration (Up)")) player_.pause(), seek(next_iteration_step(replay, replay.step()));
    if (button(">|", "the last step (End)")) player_.pause(), seek(last);
    ImGui::SetNextItemWidth(96);
    int g = static_cast<int>(granularity_);
    if (ImGui::Combo("##granularity", &g, kGranularityNames, 3)) granularity_ = static_cast<Granularity>(g);
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("how far a step on goes (keys, clicker, play): every event, the decisions only, or "
                          "whole iterations (G)");
    ImGui::SameLine();
    ImGui::SetNextItemWidth(120);
    float speed = static_cast<float>(player_.speed());
    if (ImGui::SliderFloat("steps/s", &speed, 0.25f, 2000.0f, "%.3g", ImGuiSliderFlags_Logarithmic))
        player_.set_speed(speed);
    if (player_.playing() && waiting_for_check_) {
        ImGui::SameLine();
        ImGui::TextDisabled("waiting for the validator (iteration %d checked)", checker_.checked());
    }
    if (!stop_reason_.empty()) {
        ImGui::SameLine();
        ImGui::TextDisabled("stopped: %s", stop_reason_.c_str());
    }
    int step = static_cast<int>(replay.step());
    ImGui::SetNextItemWidth(-1);
    const std::string label = "step %d / " + std::to_string(last);
    if (ImGui::SliderInt("##scrub", &step, 0, static_cast<int>(last), label.c_str(), ImGuiSliderFlags_AlwaysClamp))
        player_.pause(), seek(static_cast<std::size_t>(step));
    const Replay::State& s = replay.state();
    ImGui::Text("iteration %d", s.iteration());
    ImGui::SameLine();
    if (const Event* e = s.event())
        ImGui::TextWrapped("%s: %s", event_label(*e, s.dimension()).c_str(), describe_event(*e, s.dimension()).c_str());
    else ImGui::TextDisabled("before the first event");
}

void Viewer::events_panel() {
    if (!run_) return;
    const Replay& replay = *run_->replay;
    ImGui::SetNextItemWidth(-1);
    ImGui::InputTextWithHint("##search", "search (type, ids, numbers)", &filter_.search);
    if (ImGui::TreeNode("types shown")) {
        for (std::size_t i = 0; i < kEventTypeCount; ++i) {
            bool on = filter_.types[i];
            if (ImGui::Checkbox(std::string(event_infos()[i].name).c_str(), &on)) filter_.types[i] = on;
        }
        if (ImGui::SmallButton("all")) filter_.types.fill(true);
        ImGui::SameLine();
        if (ImGui::SmallButton("decisions only")) {
            for (std::size_t i = 0; i < kEventTypeCount; ++i)
                filter_.types[i] = event_infos()[i].layer != Layer::Mutation;
        }
        ImGui::SameLine();
        if (ImGui::SmallButton("stages only")) {
            filter_.types.fill(false);
            filter_.types[Event(StageEvent{}).index()] = true;
        }
        ImGui::TreePop();
    }
    if (!applied_filter_ || !(*applied_filter_ == filter_)) {
        filtered_ = filter_events(replay, filter_);
        applied_filter_ = filter_;
        scroll_to_current_ = true;
    }
    ImGui::Checkbox("keep the current event in view", &follow_);
    ImGui::SameLine();
    ImGui::TextDisabled("%zu", filtered_.size());
    ImGui::BeginChild("list", ImVec2(0, 0), true);
    const float row = ImGui::GetTextLineHeightWithSpacing();
    const std::size_t current = replay.step();  // event current - 1 led here
    if (scroll_to_current_ && current > 0) {
        const auto it = std::lower_bound(filtered_.begin(), filtered_.end(), static_cast<std::uint32_t>(current - 1));
        const float y = static_cast<float>(it - filtered_.begin()) * row;
        const float top = ImGui::GetScrollY(), h = ImGui::GetWindowHeight();
        if (y < top || y > top + h - 2 * row) ImGui::SetScrollY(std::max(0.0f, y - h * 0.4f));
        scroll_to_current_ = false;
    }
    if (ImGui::BeginTable("events", 3, ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingFixedFit)) {
        ImGui::TableSetupColumn("#", ImGuiTableColumnFlags_WidthFixed);
        ImGui::TableSetupColumn("type", ImGuiTableColumnFlags_WidthFixed);
        ImGui::TableSetupColumn("what", ImGuiTableColumnFlags_WidthStretch);
        ImGuiListClipper clipper;
        clipper.Begin(static_cast<int>(filtered_.size()), row);
        while (clipper.Step()) {
            for (int r = clipper.DisplayStart; r < clipper.DisplayEnd; ++r) {
                const std::uint32_t i = filtered_[static_cast<std::size_t>(r)];
                const Event& e = replay.events()[i];
                ImGui::TableNextRow();
                ImGui::TableNextColumn();
                const std::string step = std::to_string(i + 1) + "##e" + std::to_string(i);
                if (ImGui::Selectable(step.c_str(), i + 1 == current, ImGuiSelectableFlags_SpanAllColumns))
                    player_.pause(), seek(i + 1);
                ImGui::TableNextColumn();
                ImGui::TextColored(type_color(e), "%s", std::string(event_type_name(e, replay.state().dimension())).c_str());
                ImGui::TableNextColumn();
                const std::string what = describe_event(e, replay.state().dimension());
                ImGui::TextUnformatted(what.c_str());
                if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", what.c_str());
            }
        }
        ImGui::EndTable();
    }
    ImGui::EndChild();
}

void Viewer::show_finding() {
    if (!finding_) return;
    player_.pause();
    seek(finding_->step);
    select(finding_->issue.point, finding_->issue.face);
    open_inspector_ = true;
}

void Viewer::side_panel() {
    if (!ImGui::BeginTabBar("tabs")) return;
    const ImGuiTabItemFlags inspect_flags = open_inspector_ ? ImGuiTabItemFlags_SetSelected : 0;
    open_inspector_ = false;
    if (ImGui::BeginTabItem("Inspect", nullptr, inspect_flags)) inspector_tab(), ImGui::EndTabItem();
    if (ImGui::BeginTabItem("Breakpoints")) breakpoints_tab(), ImGui::EndTabItem();
    if (ImGui::BeginTabItem("Run")) run_tab(), ImGui::EndTabItem();
    if (ImGui::BeginTabItem("Display")) display_tab(), ImGui::EndTabItem();
    if (ImGui::BeginTabItem("Camera")) camera_tab(), ImGui::EndTabItem();
    const bool was_open = query_open_;
    query_open_ = ImGui::BeginTabItem("Query");
    if (query_open_) query_tab(), ImGui::EndTabItem();
    if (was_open != query_open_) query_changed_ = true;
    ImGui::EndTabBar();
    refresh_query();
}

void Viewer::inspector_tab() {
    if (!run_) return;
    const Replay& replay = *run_->replay;
    const Replay::State& s = replay.state();
    if (finding_ && finding_->step == s.step()) {
        // The broken invariant, in the validator's own numbers (its face's plane as the builder
        // had it), the point and face selected in the view.
        const ValidationIssue& f = finding_->issue;
        ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.42f, 0.42f, 1.0f));
        ImGui::TextWrapped("broken after iteration %d: %s", finding_->iteration, f.invariant.c_str());
        ImGui::PopStyleColor();
        ImGui::TextWrapped("%s", f.detail.c_str());
        if (!std::isnan(f.distance) && s.tolerance() > 0)
            ImGui::TextWrapped("%.17g = %.3g tolerances, where %.3g tolerances (%.17g) are allowed", f.distance,
                               f.distance / s.tolerance(), f.limit / s.tolerance(), f.limit);
        ImGui::Separator();
    }
    // Numbers at 3 significant digits to read, or at 17, which give every double back exactly.
    if (ImGui::Checkbox("full precision (17 digits)", &full_precision_)) report_step_ = static_cast<std::size_t>(-1),
                                                                         point_report_.reset(), face_report_.reset();
    const int digits = full_precision_ ? kFullPrecision : 3;
    auto copy_button = [](const char* id, const std::string& text) {
        ImGui::SameLine();
        if (ImGui::SmallButton(id)) ImGui::SetClipboardText(text.c_str());
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("copy, at full precision");
    };
    if (ImGui::CollapsingHeader("The current event", ImGuiTreeNodeFlags_DefaultOpen)) {
        if (const Event* e = s.event()) {
            ImGui::TextWrapped("step %zu: %s", s.step(), event_label(*e, s.dimension()).c_str());
            std::string all;
            for (const std::string& line : decision_lines(replay, kFullPrecision)) all += line + "\n";
            copy_button("copy##event", all);
        }
        for (const std::string& line : decision_lines(replay, digits)) ImGui::TextWrapped("%s", line.c_str());
    }
    ImGui::Separator();
    ImGui::SetNextItemWidth(110);
    ImGui::InputInt("point", &pick_point_input_, 1, 10);
    ImGui::SameLine();
    if (ImGui::Button("inspect##p") && pick_point_input_ >= 0 &&
        static_cast<std::size_t>(pick_point_input_) < replay.points().size())
        select(pick_point_input_, -1);
    ImGui::SetNextItemWidth(110);
    ImGui::InputInt("face", &pick_face_input_, 1, 10);
    ImGui::SameLine();
    if (ImGui::Button("inspect##f") && pick_face_input_ >= 0)
        select(-1, pick_face_input_);
    ImGui::TextDisabled("or click a point or a face in the view, or pick one here:");
    // The lists, clipped to the rows in view, so that a run of 10^6 points costs what it shows.
    auto pick_list = [&](const char* label, std::size_t count, auto&& row) {
        if (!ImGui::TreeNode(label)) return;
        ImGui::BeginChild(label, ImVec2(0, std::min(200.0f, 20.0f * static_cast<float>(count) + 8.0f)), true);
        ImGuiListClipper clipper;
        clipper.Begin(static_cast<int>(count));
        while (clipper.Step())
            for (int i = clipper.DisplayStart; i < clipper.DisplayEnd; ++i) row(static_cast<std::size_t>(i));
        ImGui::EndChild();
        ImGui::TreePop();
    };
    const std::span<const int> live = s.live_face_ids();
    pick_list(("live faces (" + std::to_string(live.size()) + ")###live faces").c_str(), live.size(), [&](std::size_t i) {
        const int id = live[i];
        const ReplayFace f = s.face_by_id(id);
        const std::string text = "face " + std::to_string(id) + ": " + std::to_string(f.polygon.size()) +
                                 " vertices, made at step " + std::to_string(f.created_step);
        if (ImGui::Selectable(text.c_str(), id == selected_face_)) select(-1, id);
    });
    pick_list(("points (" + std::to_string(s.point_count()) + ")###points").c_str(), s.point_count(), [&](std::size_t i) {
        const ReplayPoint p = s.point(static_cast<int>(i));
        std::string text = "point " + std::to_string(i) + ": " + std::string(point_status_name(p.status));
        if (p.face >= 0) text += " (face " + std::to_string(p.face) + ")";
        if (ImGui::Selectable(text.c_str(), static_cast<int>(i) == selected_point_)) select(static_cast<int>(i), -1);
    });
    if (report_step_ != s.step()) {
        // A point's or a face's history is the whole run's: kept while it stays selected (a
        // load resets the reports), and only its state now is brought up to the step.
        if (selected_point_ < 0) point_report_.reset();
        else if (point_report_ && point_report_->point == selected_point_) update_point_report(replay, *point_report_);
        else point_report_ = inspect_point(replay, selected_point_, digits);
        if (selected_face_ < 0) face_report_.reset();
        else if (face_report_ && face_report_->face == selected_face_) update_face_report(replay, *face_report_);
        else face_report_ = inspect_face(replay, selected_face_, digits);
        report_step_ = s.step();
    }
    auto history = [&](const std::vector<HistoryEntry>& h) {
        // As tall as its rows: the panel scrolls, so a long life is read whole, not in a slot.
        if (!ImGui::BeginTable("history", 3, ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV)) return;
        ImGui::TableSetupColumn("step", ImGuiTableColumnFlags_WidthFixed, 52);
        ImGui::TableSetupColumn("it.", ImGuiTableColumnFlags_WidthFixed, 34);
        ImGui::TableSetupColumn("what");
        ImGui::TableHeadersRow();
        for (const HistoryEntry& e : h) {
            ImGui::TableNextRow();
            ImGui::TableNextColumn();
            const std::string label = std::to_string(e.step) + "##h" + std::to_string(e.step);
            if (ImGui::Selectable(label.c_str(), e.step == s.step(), ImGuiSelectableFlags_SpanAllColumns))
                player_.pause(), seek(e.step);
            ImGui::TableNextColumn();
            ImGui::Text("%d", e.iteration);
            ImGui::TableNextColumn();
            if (e.step > s.step()) ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyle().Colors[ImGuiCol_TextDisabled]);
            ImGui::TextWrapped("%s", e.what.c_str());
            if (e.step > s.step()) ImGui::PopStyleColor();
        }
        ImGui::EndTable();
    };
    if (point_report_ && point_report_->point >= 0) {
        const PointReport& r = *point_report_;
        ImGui::Separator();
        ImGui::Text("point %d", r.point);
        const std::string at = number_text(r.position.x, digits) + ", " + number_text(r.position.y, digits) + ", " +
                               number_text(r.position.z, digits);
        ImGui::TextWrapped("(%s)", at.c_str());
        copy_button("copy##point", number_text(r.position.x, kFullPrecision) + " " + number_text(r.position.y, kFullPrecision) +
                                       " " + number_text(r.position.z, kFullPrecision));
        ImGui::Text("now: %s", std::string(point_status_name(r.now.status)).c_str());
        if (r.now.face >= 0) {
            ImGui::SameLine();
            ImGui::Text("of face %d", r.now.face);
        }
        if (r.has_face)
            ImGui::TextWrapped("%s above its face's plane (the builder's; tolerance %s)",
                               distance_text(r.distance, r.tolerance, digits).c_str(), number_text(r.tolerance, digits).c_str());
        std::string faces;
        for (int f : r.faces_assigned) faces += (faces.empty() ? "" : ", ") + std::to_string(f);
        ImGui::TextWrapped("assigned to: %s", faces.empty() ? "no face" : faces.c_str());
        history(r.history);
    }
    if (face_report_) {
        const FaceReport& r = *face_report_;
        ImGui::Separator();
        const std::size_t now = s.step();
        ImGui::Text("face %d  (%s)", r.face,
                    r.live                 ? "live"
                    : r.created_step == 0  ? "not in this run"
                    : !r.made_by(now)      ? "not made yet; as it will be made:"
                                           : "deleted; as it was last:");
        if (!r.polygon.empty()) {
            std::string v;
            for (int p : r.polygon) v += (v.empty() ? "" : " ") + std::to_string(p);
            ImGui::TextWrapped("vertices: %s", v.c_str());
            const Plane& p = r.plane;
            const std::string plane = "n = (" + number_text(p.normal.x, digits) + ", " + number_text(p.normal.y, digits) +
                                      ", " + number_text(p.normal.z, digits) + "), offset " + number_text(p.offset, digits);
            ImGui::TextWrapped("plane (the builder's): %s", plane.c_str());
            copy_button("copy##plane", number_text(p.normal.x, kFullPrecision) + " " + number_text(p.normal.y, kFullPrecision) +
                                           " " + number_text(p.normal.z, kFullPrecision) + " " +
                                           number_text(p.offset, kFullPrecision));
            ImGui::Text("%s %s", s.dimension() == 2 ? "length" : "area", number_text(r.area, digits).c_str());
        }
        // The whole life, ahead of the current step too (greyed there), for jumping to it.
        auto when = [&](const char* what, std::size_t step) {
            if (step == 0) return;
            if (step > now) ImGui::TextDisabled("%s at step %zu (ahead)", what, step);
            else ImGui::Text("%s at step %zu", what, step);
        };
        when("made", r.created_step);
        const std::string ended = r.absorbed_by >= 0 ? "merged into face " + std::to_string(r.absorbed_by) : "deleted";
        when(ended.c_str(), r.deleted_step);
        if (r.live && ImGui::SmallButton("save its outside points..."))
            ask_save(Saving::Points, chosen_points(replay, PointChoice::Outside, r.face),
                     "the points outside face " + std::to_string(r.face));
        if (!r.polygon.empty()) {
            const std::string label = "save the points within k tolerances of its plane...";
            if (ImGui::SmallButton(label.c_str()))
                ask_save(Saving::Points, chosen_points(replay, PointChoice::Near, r.face, near_tolerances_),
                         "the points within " + number_text(near_tolerances_, 3) + " tolerances of face " +
                             std::to_string(r.face) + "'s plane");
            ImGui::SameLine();
            ImGui::SetNextItemWidth(70);
            ImGui::InputDouble("k##near", &near_tolerances_, 0, 0, "%g");
            if (!(near_tolerances_ >= 0) || !std::isfinite(near_tolerances_)) near_tolerances_ = 1;
        }
        if (r.live) {
            ImGui::Text("conflict list: %zu points, %zu coplanar", r.conflict.size(), r.coplanar);
            if (!r.conflict.empty() && ImGui::TreeNode("conflict points")) {
                for (std::size_t i = 0; i < r.conflict.size() && i < 500; ++i) {
                    const std::string label = std::to_string(r.conflict[i]);
                    if (ImGui::SmallButton(label.c_str())) select(r.conflict[i], -1);
                    if ((i + 1) % 8) ImGui::SameLine();
                }
                ImGui::NewLine();
                ImGui::TreePop();
            }
        }
        history(r.history);
    }
}

void Viewer::breakpoints_tab() {
    ImGui::TextWrapped("Play (Space) runs to the next step that any of these stops at.");
    section("on every event of a type");
    for (std::size_t i = 0; i < kEventTypeCount; ++i) {
        bool on = breaks_.types[i];
        if (ImGui::Checkbox(std::string(event_infos()[i].name).c_str(), &on)) breaks_.types[i] = on;
        if (i % 2 == 0) ImGui::SameLine(180);
    }
    auto id_list = [&](const char* what, std::vector<int>& ids, int& input, const char* tip) {
        section(what);
        ImGui::TextDisabled("%s", tip);
        ImGui::SetNextItemWidth(120);
        ImGui::InputInt((std::string("##") + what).c_str(), &input);
        ImGui::SameLine();
        if (ImGui::Button((std::string("add##") + what).c_str()) && input >= 0 &&
            std::find(ids.begin(), ids.end(), input) == ids.end())
            ids.push_back(input);
        for (std::size_t i = 0; i < ids.size(); ++i) {
            const std::string label = std::to_string(ids[i]) + " x##" + what + std::to_string(i);
            if (ImGui::SmallButton(label.c_str())) {
                ids.erase(ids.begin() + static_cast<long>(i));
                break;
            }
            ImGui::SameLine();
        }
        ImGui::NewLine();
    };
    id_list("on a point", breaks_.points, add_point_, "at every event of its history: EP, reassigned, interior, coplanar, ...");
    id_list("on a face", breaks_.faces, add_face_, "at every event of its history: made, gives or sees EP, on the horizon, merged, ...");
    id_list("on an iteration", breaks_.iterations, add_iteration_, "when it starts (its extreme point)");
    section("on the validator");
    if (ImGui::Checkbox("the first step with a broken invariant", &breaks_.invalid) && breaks_.invalid) checked_run_ = 0;
    if (breaks_.invalid) {
        if (checker_.busy()) ImGui::ProgressBar(checker_.progress(), ImVec2(-1, 0), "checking every iteration...");
        else if (finding_) {
            ImGui::TextWrapped("broken at step %zu (after iteration %d): %s: %s", finding_->step, finding_->iteration,
                               finding_->issue.invariant.c_str(), finding_->issue.detail.c_str());
            if (ImGui::Button("show it", ImVec2(-1, 0))) show_finding();
        } else if (breaks_.invalid_step) ImGui::Text("broken at step %zu", *breaks_.invalid_step);
        else if (checker_applied_) ImGui::TextDisabled("every invariant held at every iteration");
    }
    if (!breaks_.empty() && run_) {
        ImGui::Separator();
        if (ImGui::Button("next breakpoint")) {
            if (auto k = breaks_.next_hit(*run_->replay, run_->replay->step(), run_->replay->step_count() - 1)) seek(*k);
            else notify("no breakpoint after this step", false);
        }
    }
}

void Viewer::run_tab() {
    section("input");
    int source = static_cast<int>(settings_.source);
    // The fourth, a reduced input's points, only while one is shown: it is made by a reduction.
    const char* sources[] = {"the demo", "a file", "a generator", "the reduced points"};
    ImGui::SetNextItemWidth(-1);
    bool changed = ImGui::Combo("##source", &source, sources, settings_.source == RunRequest::Source::Points ? 4 : 3);
    settings_.source = static_cast<RunRequest::Source>(source);
    if (settings_.source == RunRequest::Source::File) {
        ImGui::SetNextItemWidth(-70);
        ImGui::InputText("##path", &settings_.path);
        changed |= ImGui::IsItemDeactivatedAfterEdit();
        ImGui::SameLine();
        if (ImGui::Button("browse")) file_dialog_.open();
    } else if (settings_.source == RunRequest::Source::Generator) {
        const auto& kinds = gen::kinds();
        if (ImGui::BeginCombo("kind", settings_.kind.c_str())) {
            for (const gen::Kind& k : kinds)
                if (ImGui::Selectable(k.name, settings_.kind == k.name)) settings_.kind = k.name, changed = true;
            ImGui::EndCombo();
        }
        if (const gen::Kind* k = gen::find_kind(settings_.kind)) {
            std::string what = k->what;  // written for gen's help: a line break and its indent
            if (const std::size_t nl = what.find('\n'); nl != std::string::npos)
                what.replace(nl, what.find_first_not_of(' ', nl + 1) - nl, " ");
            ImGui::TextWrapped("%s", what.c_str());
        }
        // Each kind shows the parameters it takes, with gen's limits. 0 for the lattice's side
        // or a cylinder's rings or points a ring: derived from the points wanted, as gen does.
        const bool lattice = settings_.kind == "lattice", cylinder = settings_.kind == "cylinder";
        auto whole = [&]<class T>(const char* label, T& value, int lo, int hi, int step = 1, int step_fast = 100) {
            int v = static_cast<int>(std::min<long long>(static_cast<long long>(value), hi));
            if (ImGui::InputInt(label, &v, step, step_fast)) value = static_cast<T>(std::clamp(v, lo, hi));
            changed |= ImGui::IsItemDeactivatedAfterEdit();
        };
        constexpr int most = kMaxGeneratedPoints;
        if (lattice) whole("k, a side", settings_.params.k, 0, 215);  // 215^3 <= most
        if (cylinder) {
            whole("rings", settings_.params.rings, 0, most);
            whole("per ring", settings_.params.per_ring, 0, most);
        }
        if (lattice || cylinder) ImGui::TextDisabled("0: from the points wanted");
        if (!lattice || settings_.params.k == 0) whole("points", settings_.params.n, 1, most, 100, 10000);
        if (!lattice && !cylinder) {  // the other kinds are random
            ImGui::InputScalar("seed", ImGuiDataType_U64, &settings_.params.seed);
            changed |= ImGui::IsItemDeactivatedAfterEdit();
        }
        if (settings_.kind == "shell") {
            ImGui::InputDouble("width", &settings_.params.width, 0, 0, "%.3g");
            settings_.params.width = std::clamp(settings_.params.width, 0.0, 2.0);
            changed |= ImGui::IsItemDeactivatedAfterEdit();
        } else if (settings_.kind == "clusters") {
            ImGui::InputDouble("spread", &settings_.params.spread, 0, 0, "%.3g");
            settings_.params.spread = std::clamp(settings_.params.spread, 0.0, 1.0);
            changed |= ImGui::IsItemDeactivatedAfterEdit();
            whole("centres", settings_.params.centres, 1, most);
        } else if (settings_.kind == "far") {
            ImGui::InputDouble("offset", &settings_.params.offset, 0, 0, "%.6g");
            if (!std::isfinite(settings_.params.offset)) settings_.params.offset = 1e6;
            changed |= ImGui::IsItemDeactivatedAfterEdit();
        }
    }
    section("tolerance");
    ImGui::InputDouble("eps", &settings_.tolerance, 0, 0, "%.6g");
    if (!(settings_.tolerance >= 0) || !std::isfinite(settings_.tolerance)) settings_.tolerance = 0;
    changed |= ImGui::IsItemDeactivatedAfterEdit();
    ImGui::TextDisabled("0 derives it from the data");
    if (run_) ImGui::Text("this run: %s", number_text(run_->replay->state().tolerance()).c_str());
    section("vertex limit");
    int limit = settings_.max_vertices;
    if (ImGui::InputInt("max vertices", &limit, 1, 10)) settings_.max_vertices = limit <= 0 ? 0 : std::max(limit, 4);
    changed |= ImGui::IsItemDeactivatedAfterEdit();
    ImGui::TextDisabled("0: the whole hull; K >= 4: a greedy hull of K vertices");
    if (ImGui::Button("re-run", ImVec2(-1, 0)) || (changed && settings_.source != RunRequest::Source::File)) rerun();
    else if (changed && !settings_.path.empty()) rerun();
    ImGui::TextDisabled("a re-run keeps the current step where it still exists");
    if (run_) {
        section("this run");
        const Replay& r = *run_->replay;
        ImGui::Text("%s", run_->request.name().c_str());
        ImGui::Text("%zu points, %zu events, %d-D", r.points().size(), r.step_count() - 1, r.state().dimension());
        if (run_->from_trace) ImGui::TextDisabled("from a trace");
        ImGui::Text("opened in %s s", number_text(run_->seconds).c_str());
        outside_plot();
        reduce_section();
        compare_section();
    }
}

// The run's points shrunk to a small set that still fails, as `hullscope reduce` does, then
// opened in place of the run.
void Viewer::reduce_section() {
    section("reduce this input");
    ImGui::TextWrapped("shrink the points to a small set that still fails, as `hullscope reduce` does, and open it");
    if (run_->request.source == RunRequest::Source::Points && !reduce_summary_.empty())
        ImGui::TextWrapped("this run: %s", reduce_summary_.c_str());
    using Kind = reduce::PredicateChoice::Kind;
    const char* kinds[] = {"hullscope's check finds a broken invariant", "the build's status is failed",
                           "the vertices differ from Qhull's", "a command fails on the points"};
    int kind = static_cast<int>(reduce_choice_.kind);
    ImGui::SetNextItemWidth(-1);
    if (ImGui::Combo("##predicate", &kind, kinds, 4)) reduce_choice_.kind = static_cast<Kind>(kind);
    if (reduce_choice_.kind == Kind::Invalid) {
        const std::string shown = reduce_choice_.invariant.empty() ? "any invariant" : reduce_choice_.invariant;
        if (ImGui::BeginCombo("invariant", shown.c_str())) {
            if (ImGui::Selectable("any invariant", reduce_choice_.invariant.empty())) reduce_choice_.invariant.clear();
            for (std::string_view name : kInvariantNames)
                if (ImGui::Selectable(std::string(name).c_str(), reduce_choice_.invariant == name))
                    reduce_choice_.invariant = std::string(name);
            ImGui::EndCombo();
        }
    } else if (reduce_choice_.kind == Kind::Test) {
        ImGui::SetNextItemWidth(-1);
        ImGui::InputTextWithHint("##command", "my_hull {}   ({}: the candidate file)", &reduce_choice_.command);
        ImGui::SetNextItemWidth(100);
        ImGui::InputDouble("timeout (s)", &reduce_choice_.timeout_s, 0, 0, "%g");
        if (!(reduce_choice_.timeout_s > 0) || !std::isfinite(reduce_choice_.timeout_s)) reduce_choice_.timeout_s = 30;
    }
    if (reducer_.busy()) {
        const reduce::Progress p = reducer_.progress();
        const std::string text = std::to_string(p.points) + " points still fail (" + reduce::stage_name(p.stage) +
                                 ", round " + std::to_string(p.round) + ", " + std::to_string(p.runs) + " runs)";
        const float fraction = p.steps > 0 ? static_cast<float>(p.step) / static_cast<float>(p.steps) : 0.0f;
        ImGui::ProgressBar(fraction, ImVec2(-1, 0), text.c_str());
        if (ImGui::Button("cancel (open the smallest so far)", ImVec2(-1, 0))) reducer_.cancel();
        return;
    }
    const bool needs_command = reduce_choice_.kind == Kind::Test && reduce_choice_.command.find("{}") == std::string::npos;
    if (needs_command) ImGui::TextDisabled("the command must hold {}, where the candidate file's path goes");
    ImGui::BeginDisabled(needs_command);
    if (ImGui::Button("reduce", ImVec2(-1, 0))) {
        const Replay& replay = *run_->replay;
        ReduceRequest request;
        request.predicate = reduce_choice_;
        request.points.assign(replay.points().begin(), replay.points().end());
        request.dimension = run_->options.input_dimension;
        request.options = run_->options;
        reducing_name_ = run_->request.name();
        reducer_.start(std::move(request));
    }
    ImGui::EndDisabled();
}

void Viewer::poll_reducer() {
    std::optional<ReduceOutcome> done = reducer_.take();
    if (!done) return;
    if (!done->error.empty()) {
        notify("reduce " + reducing_name_ + ": " + done->error, true);
        return;
    }
    const std::size_t kept = done->smallest.points.size();
    if (kept == 0) {
        notify("reduce " + reducing_name_ + ": cancelled before a smaller set was found", false);
        return;
    }
    std::string ids;
    for (std::size_t i = 0; i < kept && i < 12; ++i) {
        if (i) ids += ' ';
        ids += std::to_string(done->smallest.ids[i]);
    }
    if (kept > 12) ids += " ...";
    reduce_summary_ = std::to_string(kept) + " of " + std::to_string(done->input_points) +
                      " points still fail (input ids " + ids + ") after " + std::to_string(done->runs) + " runs in " +
                      number_text(done->seconds) + " s" + (done->cancelled ? ", cancelled" : "") +
                      (done->finding.empty() ? "" : ": " + done->finding);
    RunRequest r = settings_;
    r.source = RunRequest::Source::Points;
    r.points = std::move(done->smallest.points);
    r.dimension = run_ ? run_->options.input_dimension : 3;
    r.label = "reduced " + reducing_name_ + " (" + std::to_string(kept) + " of " + std::to_string(done->input_points) +
              " points)";
    r.keep_step = 0;
    loader_.start(std::move(r));
}

// The farthest outside point's distance at each iteration, the current one marked in the
// overlay: where a greedy hull's error stops falling is a good vertex limit.
void Viewer::outside_plot() {
    const OutsideCurve& c = outside_curve_;
    if (c.distance.empty()) return;
    section("farthest outside point, by iteration");
    const std::size_t now = c.begun_by(run_->replay->step());
    std::string overlay;
    if (now > 0)
        overlay = "iteration " + std::to_string(now) + ", " + std::to_string(c.vertices[now - 1]) + " vertices: " +
                  number_text(c.distance[now - 1]);
    ImGui::PlotLines("##outside", c.distance.data(), static_cast<int>(c.distance.size()), 0, overlay.c_str(), 0.0f,
                     FLT_MAX, ImVec2(ImGui::GetContentRegionAvail().x, 90));
    hint(("from " + std::to_string(c.vertices.front()) + " to " + std::to_string(c.vertices.back() + 1) +
          " vertices; the height: the extreme point's distance above its face").c_str());
}

// ---- the query tool (ui/query_tool.hpp) -------------------------------------------------------

void Viewer::query_tab() {
    section("ask the hull at this step");
    int ray = query_input_.ray ? 1 : 0;
    query_changed_ |= ImGui::RadioButton("a point", &ray, 0);
    ImGui::SameLine();
    query_changed_ |= ImGui::RadioButton("a ray", &ray, 1);
    query_input_.ray = ray == 1;
    auto vec = [&](const char* label, Vec3& v) {
        double xyz[3] = {v.x, v.y, v.z};
        ImGui::SetNextItemWidth(-60);
        if (ImGui::InputScalarN(label, ImGuiDataType_Double, xyz, 3, nullptr, nullptr, "%.6g")) {
            if (std::isfinite(xyz[0]) && std::isfinite(xyz[1]) && std::isfinite(xyz[2])) v = {xyz[0], xyz[1], xyz[2]};
            query_changed_ = true;
        }
    };
    if (query_input_.ray) {
        vec("origin", query_input_.origin);
        vec("direction", query_input_.direction);
    } else {
        vec("point", query_input_.point);
    }
    hint(query_input_.ray ? "or click the view: the ray from the eye through the cursor; or Shift+drag: "
                            "a ray from where the drag starts towards the cursor, at the target's depth"
                          : "or click the view: the point under the cursor at the target's depth");
    section("the answer");
    for (const std::string& line : query_answer_.lines) ImGui::TextWrapped("%s", line.c_str());
    if (!query_answer_.asked || query_answer_.planes.empty()) return;
    section(query_input_.ray ? "where it crosses each plane (t), in order" : "each plane's signed distance, largest first");
    const double tolerance = run_ ? run_->replay->state().tolerance() : 0;
    if (ImGui::BeginTable("planes", 3, ImGuiTableFlags_ScrollY | ImGuiTableFlags_RowBg, ImVec2(0, 220))) {
        ImGui::TableSetupColumn("face");
        ImGui::TableSetupColumn(query_input_.ray ? "t" : "distance");
        ImGui::TableSetupColumn(query_input_.ray ? "" : "in tolerances");
        ImGui::TableSetupScrollFreeze(0, 1);
        ImGui::TableHeadersRow();
        ImGuiListClipper clipper;
        clipper.Begin(static_cast<int>(query_answer_.planes.size()));
        while (clipper.Step())
            for (int i = clipper.DisplayStart; i < clipper.DisplayEnd; ++i) {
                const PlaneReading& r = query_answer_.planes[static_cast<std::size_t>(i)];
                ImGui::TableNextRow();
                ImGui::TableNextColumn();
                ImGui::Text("%d", r.face);
                ImGui::TableNextColumn();
                ImGui::Text("%s", number_text(r.value, 6).c_str());
                ImGui::TableNextColumn();
                if (query_input_.ray) ImGui::TextDisabled("%s", r.going_in ? "going in" : "coming out");
                else if (tolerance > 0) ImGui::TextDisabled("%s", number_text(r.value / tolerance, 3).c_str());
            }
        ImGui::EndTable();
    }
}

// The answer for the question and the step now, and the marks the view draws while the tab is open.
void Viewer::refresh_query() {
    if (!run_) return;
    const std::size_t step = run_->replay->step();
    if (query_open_ && (query_changed_ || step != query_step_ || run_serial_ != query_serial_)) {
        const Sphere& b = scenes_->bounds();
        const Vec3 centre{b.centre.x, b.centre.y, b.centre.z};
        const double reach = length(query_input_.origin - centre) + 2 * b.radius;
        query_answer_ = answer_query(run_->replay->state(), query_input_, run_->replay->state().tolerance(), reach);
        query_step_ = step, query_serial_ = run_serial_;
        frame_options_.extra = query_answer_.marks;
        frame_dirty_ = true;
    } else if (!query_open_ && !frame_options_.extra.empty()) {
        frame_options_.extra = {};
        frame_dirty_ = true;
    }
    query_changed_ = false;
}

// The point under the cursor at the depth of the camera's target: of the ray through the
// pixel, the point nearest the target (r.base), taken from the target's side.
glm::dvec3 Viewer::at_target_depth(glm::vec2 px, glm::vec2 size) const {
    const Ray r = pick_ray(camera_, px, size);
    return r.base + (r.from_base + r.direction * glm::dot(-r.from_base, r.direction));
}

void Viewer::set_query_from_click(glm::vec2 px, glm::vec2 size) {
    if (query_input_.ray) {
        const Ray r = pick_ray(camera_, px, size);
        query_input_.origin = {r.origin().x, r.origin().y, r.origin().z};
        query_input_.direction = {r.direction.x, r.direction.y, r.direction.z};
    } else {
        const glm::dvec3 p = at_target_depth(px, size);
        query_input_.point = {p.x, p.y, p.z};
    }
    query_changed_ = true;
}

void Viewer::display_tab() {
    bool changed = false;
    section("points by status");
    for (std::size_t i = 0; i < std::size(kStatusNames); ++i)
        if (i != static_cast<std::size_t>(PointStatus::Removed))
            changed |= ImGui::Checkbox(kStatusNames[i], &frame_options_.point_status[i]);
    section("the hull");
    changed |= ImGui::Checkbox("faces", &frame_options_.faces);
    ImGui::SameLine(120);
    changed |= ImGui::Checkbox("edges", &frame_options_.edges);
    changed |= ImGui::SliderFloat("face opacity", &frame_options_.face_opacity, 0.0f, 1.0f, "%.2f");
    changed |= ImGui::Checkbox("the iteration (EP, visible faces, cone, merges, repairs)", &frame_options_.iteration);
    ImGui::Indent();
    ImGui::BeginDisabled(!frame_options_.iteration);
    changed |= ImGui::Checkbox("its horizon", &frame_options_.horizon);
    ImGui::EndDisabled();
    ImGui::Unindent();
    changed |= ImGui::Checkbox("conflict lists (a line from each outside point to its face)",
                               &frame_options_.conflict_lines);
    section("labels");
    changed |= ImGui::Checkbox("point ids", &frame_options_.point_labels);
    ImGui::SameLine(120);
    changed |= ImGui::Checkbox("face ids", &frame_options_.face_labels);
    if (run_ && frame_options_.point_labels && run_->replay->points().size() > 2000)
        ImGui::TextDisabled("(%zu labels: slow and crowded)", run_->replay->points().size());
    if (ImGui::Checkbox("caption and legend", &show_overlay_)) view_dirty_ = true;
    if (changed) frame_dirty_ = true;
    section("export");
    const char* sizes[] = {"1280x720, as `hullscope render`", "the view's size", "1920x1080"};
    ImGui::SetNextItemWidth(-1);
    ImGui::Combo("##export size", &export_size_, sizes, 3);
    ImGui::BeginDisabled(!run_);
    if (ImGui::Button("screenshot (PNG)...", ImVec2(-1, 0))) ask_save(Saving::Screenshot);
    if (run_) {
        const int last = static_cast<int>(run_->replay->step_count() - 1);
        if (animate_to_ <= 0 || animate_to_ > last) animate_from_ = static_cast<int>(run_->replay->step()),
                                                    animate_to_ = std::min(last, animate_from_ + 99);
        int range[2] = {animate_from_, animate_to_};
        ImGui::SetNextItemWidth(160);
        if (ImGui::InputInt2("steps", range)) {
            animate_from_ = std::clamp(range[0], 0, last);
            animate_to_ = std::clamp(range[1], animate_from_, last);
        }
        ImGui::SameLine();
        ImGui::SetNextItemWidth(60);
        ImGui::InputDouble("fps", &animate_fps_, 0, 0, "%g");
        animate_fps_ = std::isfinite(animate_fps_) ? std::clamp(animate_fps_, 0.5, 50.0) : 4;
    }
    if (ImGui::Button("animation of those steps (GIF)...", ImVec2(-1, 0))) ask_save(Saving::Animation);
    ImGui::EndDisabled();
}

void Viewer::camera_tab() {
    bool changed = false;
    if (ImGui::Button("fit (F)")) fit_camera();
    ImGui::SameLine();
    changed |= ImGui::Checkbox("orthographic", &camera_.orthographic);
    section("preset views");
    const std::pair<const char*, Preset> presets[] = {
        {"front", Preset::Front}, {"side", Preset::Side}, {"top", Preset::Top}, {"iso", Preset::Iso}};
    for (const auto& [name, preset] : presets) {
        if (ImGui::Button(name, ImVec2(64, 0))) apply_preset(camera_, preset), changed = true;
        ImGui::SameLine();
    }
    ImGui::NewLine();
    section("orbit");
    auto slider = [](const char* name, double& v, double lo, double hi, const char* format) {
        return ImGui::SliderScalar(name, ImGuiDataType_Double, &v, &lo, &hi, format);
    };
    changed |= slider("yaw", camera_.yaw, -180, 180, "%.1f");
    changed |= slider("pitch", camera_.pitch, -89, 89, "%.1f");
    changed |= slider("fov", camera_.fov, 5, 120, "%.0f");
    section("as JSON (also for `hullscope render --camera`)");
    if (ImGui::Button("copy")) {
        camera_text_ = camera_json(camera_, scenes_ ? scenes_->bounds() : Sphere{});
        ImGui::SetClipboardText(camera_text_.c_str());
    }
    ImGui::SameLine();
    bool apply = false;
    if (ImGui::Button("paste")) {
        if (const char* clip = ImGui::GetClipboardText()) camera_text_ = clip;
        apply = true;
    }
    ImGui::SameLine();
    apply |= ImGui::Button("apply");
    if (apply) {
        Camera c = camera_;
        const Sphere* scene = scenes_ ? &scenes_->bounds() : nullptr;
        if (std::string e = apply_camera_json(camera_text_, c, scene); e.empty()) camera_ = c, changed = true;
        else notify(e, true);
    }
    ImGui::InputTextMultiline("##json", &camera_text_, ImVec2(-1, 90));
    if (changed && scenes_) clamp_view(camera_, scenes_->bounds(), view_limits(scenes_->bounds()));  // a wide fov
    if (changed) view_dirty_ = true;
}

void Viewer::status_bar() {
    if (run_) {
        const Replay::State& s = run_->replay->state();
        ImGui::Text("step %zu / %zu", s.step(), run_->replay->step_count() - 1);
        ImGui::SameLine();
        ImGui::TextDisabled("|");
        ImGui::SameLine();
        ImGui::Text("%s", s.event() ? event_label(*s.event(), s.dimension()).c_str() : "start");
        ImGui::SameLine();
        ImGui::TextDisabled("| iteration %d | %zu points | %zu %s | %zu hull vertices | frame %.1f ms (scene %.1f, view %.1f)",
                            s.iteration(), s.point_count(), face_count_, s.dimension() == 2 ? "edges" : "faces",
                            vertex_count_, last_frame_ms_, frame_build_ms_, view_draw_ms_);
        ImGui::SameLine();
    }
    if (message_shown()) {
        ImGui::TextDisabled("|");
        ImGui::SameLine();
        if (message_is_error_) ImGui::TextColored(ImVec4(1.0f, 0.42f, 0.42f, 1.0f), "%s", message_.c_str());
        else ImGui::TextUnformatted(message_.c_str());
    }
}

void Viewer::progress_overlay() {
    if (!loader_.busy()) return;
    ImGui::SetNextWindowPos(ImVec2(view_.x + view_.w * 0.5f, view_.y + 40), ImGuiCond_Always, ImVec2(0.5f, 0));
    ImGui::SetNextWindowSize(ImVec2(360, 0));
    if (ImGui::Begin("##progress", nullptr,
                     ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings |
                         ImGuiWindowFlags_NoFocusOnAppearing)) {
        const float p = loader_.progress();
        const std::string stage = loader_.stage();
        if (p >= 0) ImGui::ProgressBar(p, ImVec2(-1, 0), (stage + " " + std::to_string(static_cast<int>(p * 100)) + "%").c_str());
        else ImGui::ProgressBar(static_cast<float>(std::fmod(ImGui::GetTime() * 0.5, 1.0)), ImVec2(-1, 0),
                                (stage + "...").c_str());
    }
    ImGui::End();
}

// ---------------------------------------------------------------------------------------------
// The view

void Viewer::draw_view() {
    redraw_ = Redraw::None;
    if (!run_ || !scenes_) return;
    // ImGui's coordinates are window points; the targets are in framebuffer pixels.
    const ImVec2 scale = ImGui::GetIO().DisplayFramebufferScale;
    const int w = static_cast<int>(view_.w * scale.x), h = static_cast<int>(view_.h * scale.y);
    if (w < 16 || h < 16) {
        still_calls_.clear();  // nothing left pending, so that the loop may sleep
        return;
    }
    if (fit_pending_) {
        fit_camera();
        if (!camera_option_applied_ && !options_.camera_json.empty()) {
            Camera c = camera_;
            if (std::string e = apply_camera_json(options_.camera_json, c, &scenes_->bounds()); e.empty()) {
                camera_ = c;
            } else {
                notify(e, true);
                std::cerr << "hullscope view: " << e << '\n';
            }
        }
        camera_option_applied_ = true;
        fit_pending_ = false;
    }
    if (frame_dirty_) {
        const Replay::State& s = run_->replay->state();
        face_count_ = s.face_count();
        full_stale_ = moving_stale_ = true;
        frame_dirty_ = false;
        view_dirty_ = true;
    }
    const bool moving = dragging_ || player_.playing() || ms_between(last_motion_, Clock::now()) < 250;
    // A frame's float positions are about the target it was built for: a view moved or zoomed
    // far from it needs the frame built again.
    if (!frame_space_serves(frame_.scene.space, camera_)) full_stale_ = true;
    if (!frame_space_serves(moving_frame_.scene.space, camera_)) moving_stale_ = true;
    if (view_dirty_ && moving) refine_pending_ = true;
    if (!moving && refine_pending_) view_dirty_ = true, refine_pending_ = false;
    if (moving ? moving_stale_ : full_stale_) {
        const Clock::time_point t0 = Clock::now();
        FrameOptions o = frame_options_;
        o.selected_point = selected_point_;
        o.selected_face = selected_face_;
        if (moving) o.point_budget = kMovingPointBudget;
        const ExtraMarks marks = divergence_marks(false);
        o.extra.points.insert(o.extra.points.end(), marks.points.begin(), marks.points.end());
        o.extra.lines.insert(o.extra.lines.end(), marks.lines.begin(), marks.lines.end());
        o.extra.legend.insert(o.extra.legend.end(), marks.legend.begin(), marks.legend.end());
        (moving ? moving_frame_ : frame_) = scenes_->build(o, scenes_->space(camera_));
        vertex_count_ = (moving ? moving_frame_ : frame_).vertex_count;
        (moving ? moving_stale_ : full_stale_) = false;
        frame_build_ms_ = ms_between(t0, Clock::now());
        scene_ms_.push_back(frame_build_ms_);
        view_dirty_ = true;
    }
    if (view_dirty_) other_dirty_ = true;  // the camera moved or the step changed: B follows
    const bool first_shown = shown_target_ && still_targets_[0] && shown_target_ == &*still_targets_[0];
    const int back = first_shown ? 1 : 0;
    std::optional<OffscreenTarget>& target = moving ? moving_target_ : still_targets_[back];
    Frame& frame = moving ? moving_frame_ : still_frames_[back];
    if (!target || target->width() != w || target->height() != h) {
        if (shown_target_ == (target ? &*target : nullptr)) shown_target_ = nullptr, shown_frame_ = nullptr;
        target.reset();
        target.emplace(gl_, w, h, moving ? 0 : still_samples_);
        view_dirty_ = true;
    }
    if (moving) still_calls_.clear();  // a motion abandons a still picture half drawn
    // In one go: the moving picture, the very first one (nothing to show meanwhile), and one
    // of a new size (the old picture would be shown at the old size until the new is whole).
    const bool resized = shown_target_ && (shown_target_->width() != w || shown_target_->height() != h);
    if ((view_dirty_ || !shown_target_ || resized) && (moving || !shown_target_ || resized)) {
        if (!moving) frame = frame_;
        const Clock::time_point t0 = Clock::now();
        target->bind();
        renderer_->draw(frame.scene, camera_, w, h);
        draw_overlay(frame, w, h);
        target->resolve();
        shown_target_ = &*target;
        shown_frame_ = &frame;
        redraw_ = moving ? Redraw::Moving : Redraw::Still;
        if (moving) refine_pending_ = true;  // the full picture follows once the motion stops
        view_draw_ms_ = ms_between(t0, Clock::now());
        view_dirty_ = false;
        still_calls_.clear();
    } else if (view_dirty_) {
        frame = frame_;  // a copy, a few MB at most: the parts take several frames
        still_calls_ = draw_calls(frame.scene, kStillPart);
        still_next_ = 0;
        view_dirty_ = false;
    }
    if (!still_calls_.empty()) draw_still_parts(frame, *target, w, h);
    int fh = 0;
    glfwGetFramebufferSize(window_, nullptr, &fh);
    shown_target_->present(0, static_cast<int>(view_.x * scale.x), fh - static_cast<int>(view_.y * scale.y) - h);
    if (other_ && other_scenes_) draw_other_view(moving, h);
}

// Quit? (Ctrl+Q with a run shown): Enter or the button quits, Esc or Cancel stays.
void Viewer::quit_dialog() {
    if (quit_asked_ && !ImGui::IsPopupOpen("Quit hullscope?")) ImGui::OpenPopup("Quit hullscope?");
    if (!ImGui::BeginPopupModal("Quit hullscope?", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
    ImGui::Text("Close the window? The run shown is kept only if saved (File > Save the run as a trace).");
    if (ImGui::Button("Quit (Enter)")) glfwSetWindowShouldClose(window_, GLFW_TRUE), quit_asked_ = false;
    ImGui::SameLine();
    if (ImGui::Button("Cancel (Esc)")) quit_asked_ = false;
    if (!quit_asked_) ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
}

// ---------------------------------------------------------------------------------------------
// Comparing two runs

void Viewer::start_compare(const std::string& path) { other_loader_.start(file_request(path)); }

void Viewer::stop_compare() {
    other_.reset();
    other_scenes_.reset();
    other_target_.reset();
    diff_.reset();
    frame_dirty_ = true;
}

void Viewer::poll_compare() {
    std::optional<LoadedRun> loaded = other_loader_.take();
    if (!loaded) return;
    if (!loaded->error.empty()) return said_unopened(*loaded, " to compare");
    other_ = std::move(loaded);
    other_scenes_ = std::make_unique<ReplayScene>(*other_->replay);
    other_dirty_ = true;
    compute_diff();
}

// The diff of the two runs (run_diff.hpp), B's points matched to A's by position; said in the
// status bar.
void Viewer::compute_diff() {
    if (!run_ || !other_) return;
    DiffOptions options;
    options.align = true;
    options.b_to_a = map_points_by_position(run_->replay->points(), other_->replay->points());
    options.same_program = run_->program == other_->program;
    diff_ = diff_runs({run_->replay->points(), &run_->replay->log()}, {other_->replay->points(), &other_->replay->log()},
                      options);
    const std::string b = other_->request.name();
    if (const auto& d = diff_->divergence)
        notify("compared with " + b + ": the runs part at step " + std::to_string(d->step_a) + " (" + d->what +
                   "): " + d->detail,
               false);
    else
        notify("compared with " + b + ": the runs agree, " + std::to_string(diff_->compared) + " events alike", false);
    frame_dirty_ = true;
    follow_other();
}

// B stands at the step aligned with A's.
void Viewer::follow_other() {
    if (!run_ || !other_ || !diff_) return;
    Replay& b = *other_->replay;
    const std::size_t a = run_->replay->step();
    const std::size_t want =
        std::min(a < diff_->b_step_at.size() ? diff_->b_step_at[a] : b.step_count() - 1, b.step_count() - 1);
    if (b.step() == want) return;
    b.seek(want);
    other_dirty_ = true;
}

// What differs at the divergence, in one run's view: its points ringed and labelled, its faces
// outlined; nothing at another step.
ExtraMarks Viewer::divergence_marks(bool b) const {
    ExtraMarks marks;
    if (!diff_ || !diff_->divergence || !run_ || !other_) return marks;
    const Divergence& d = *diff_->divergence;
    const Replay& r = b ? *other_->replay : *run_->replay;
    if (r.step() != (b ? d.step_b : d.step_a)) return marks;
    const Rgba colour{255, 64, 220, 255};  // magenta: no status, face or decision has it
    const std::span<const Vec3> points = r.points();
    for (int p : b ? d.points_b : d.points_a)
        if (p >= 0 && static_cast<std::size_t>(p) < points.size())
            marks.points.push_back({points[static_cast<std::size_t>(p)], "differs", colour});
    for (int f : b ? d.faces_b : d.faces_a) {
        const std::optional<ReplayFace> face = face_at_step(r, f);
        const std::span<const int> polygon = face ? face->polygon : std::span<const int>();
        for (std::size_t i = 0; i < polygon.size(); ++i) {
            const auto u = static_cast<std::size_t>(polygon[i]), v = static_cast<std::size_t>(polygon[(i + 1) % polygon.size()]);
            if (u < points.size() && v < points.size()) marks.lines.push_back({points[u], points[v], colour});
        }
    }
    if (!marks.empty())
        marks.legend.push_back({LegendEntry::Mark::Line, colour, std::string("differs from ") + (b ? "the left" : "the right")});
    return marks;
}

void Viewer::draw_other_view(bool moving, int h) {
    const ImVec2 scale = ImGui::GetIO().DisplayFramebufferScale;
    const int w = static_cast<int>(other_view_.w * scale.x);
    if (w < 16 || h < 16) return;
    if (!other_target_ || other_target_->width() != w || other_target_->height() != h)
        other_target_.emplace(gl_, w, h, 0), other_dirty_ = true;
    if (other_dirty_) {
        FrameOptions o = frame_options_;
        o.source = other_->request.name();
        o.selected_point = o.selected_face = -1;
        o.extra = divergence_marks(true);
        if (moving) o.point_budget = kMovingPointBudget;
        const Frame frame = other_scenes_->build(o, other_scenes_->space(camera_));
        other_target_->bind();
        renderer_->draw(frame.scene, camera_, w, h);
        draw_overlay(frame, w, h);
        other_target_->resolve();
        other_dirty_ = moving;  // drawn in full once the motion stops
    }
    int fh = 0;
    glfwGetFramebufferSize(window_, nullptr, &fh);
    other_target_->present(0, static_cast<int>(other_view_.x * scale.x), fh - static_cast<int>(other_view_.y * scale.y) - h);
}

// The Run tab's account of the comparison, and its controls.
void Viewer::compare_section() {
    section("compared with");
    if (other_loader_.busy()) ImGui::TextDisabled("opening the run to compare with...");
    if (!other_ || !diff_) {
        ImGui::TextDisabled("no run: File > Compare with a run..., or view --compare FILE");
        return;
    }
    const RunDiff& d = *diff_;
    ImGui::TextWrapped("%s (right): %zu points, %zu events", other_->request.name().c_str(),
                       other_->replay->points().size(), d.events_b);
    if (d.divergence) {
        ImGui::TextWrapped("the runs part at step %zu (step %zu on the right), after %zu events alike: %s: %s",
                           d.divergence->step_a, d.divergence->step_b, d.compared, d.divergence->what.c_str(),
                           d.divergence->detail.c_str());
        if (ImGui::Button("go to where they part")) player_.pause(), seek(d.divergence->step_a);
        ImGui::SameLine();
    } else {
        ImGui::TextWrapped("the runs agree: %zu events alike", d.compared);
    }
    if (ImGui::Button("stop comparing")) stop_compare();
    const std::string hulls = d.same_hull() ? "the final hulls have the same " + std::to_string(d.vertices_a) + " vertices"
                                            : "the final hulls differ: " + std::to_string(d.only_in_a.size()) +
                                                  " vertices of this run only, " + std::to_string(d.only_in_b.size()) +
                                                  " of the other's only";
    ImGui::TextWrapped("%s", hulls.c_str());
}

void Viewer::draw_overlay(const Frame& frame, int w, int h) {
    if (show_overlay_) return overlay_->draw(frame.overlay, camera_, w, h);
    OverlayContent labels_only;
    labels_only.compact = true;
    labels_only.labels = frame.overlay.labels;
    labels_only.arrows = frame.overlay.arrows;
    overlay_->draw(labels_only, camera_, w, h);
}

// The next parts of the still picture, as many as the budget allows (at least one). Each is
// finished before the clock is read: llvmpipe would otherwise do the work at the next copy.
void Viewer::draw_still_parts(const Frame& frame, OffscreenTarget& target, int w, int h) {
    const Clock::time_point t0 = Clock::now();
    target.bind();
    do {
        renderer_->draw(frame.scene, camera_, w, h, std::span(&still_calls_[still_next_++], 1));
        gl_.Finish();
    } while (still_next_ < still_calls_.size() && ms_between(t0, Clock::now()) < kStillBudgetMs);
    if (still_next_ == still_calls_.size()) {
        draw_overlay(frame, w, h);
        target.resolve();
        shown_target_ = &target;
        shown_frame_ = &frame;
        still_calls_.clear();
    }
    redraw_ = Redraw::Still;
    view_draw_ms_ = ms_between(t0, Clock::now());
}

// The size a picture is exported at: render's 1280x720, the view's, or 1920x1080.
std::pair<int, int> Viewer::export_pixels() const {
    if (export_size_ == 1) {
        const ImVec2 scale = ImGui::GetIO().DisplayFramebufferScale;
        return {std::max(16, static_cast<int>(view_.w * scale.x)), std::max(16, static_cast<int>(view_.h * scale.y))};
    }
    return export_size_ == 2 ? std::pair{1920, 1080} : std::pair{1280, 720};
}

// The current step as `hullscope render` draws it at w x h: this camera, these toggles, the
// caption and legend.
Image Viewer::picture(int w, int h) {
    FrameOptions o = frame_options_;
    o.selected_point = selected_point_, o.selected_face = selected_face_;
    const Frame frame = scenes_->build(o, scenes_->space(camera_));
    OffscreenTarget target(gl_, w, h);
    target.bind();
    renderer_->draw(frame.scene, camera_, w, h);
    overlay_->draw(frame.overlay, camera_, w, h);
    view_dirty_ = true;  // the window's framebuffer is bound again at the next draw
    return target.read();
}

// A name to offer for a file made from the run: its input's name without the extension, or
// the demo's or generator's, with anything but letters, digits, '.', '-' and '_' made '_'.
std::string Viewer::file_stem() const {
    std::string name = run_->request.name();
    if (run_->request.source == RunRequest::Source::File) name = std::filesystem::path(name).stem().string();
    for (char& c : name)
        if (!std::isalnum(static_cast<unsigned char>(c)) && c != '.' && c != '-' && c != '_') c = '_';
    return name.empty() ? std::string("run") : name;
}

void Viewer::ask_save(Saving what, std::vector<int> points, std::string what_text) {
    if (!run_) return;
    saving_ = what;
    saving_points_ = std::move(points);
    saving_what_ = std::move(what_text);
    const std::string stem = file_stem(), step = std::to_string(run_->replay->step());
    switch (what) {
        case Saving::Trace: file_dialog_.save("Save the run as a trace", stem + ".trace"); break;
        case Saving::Points:
            file_dialog_.save("Save " + saving_what_ + " (" + std::to_string(saving_points_.size()) +
                                  "): .txt, .off, .obj or .ply",
                              stem + "-points.txt");
            break;
        case Saving::Hull: file_dialog_.save("Save the hull at step " + step + ": .off, .obj, .json or .hull", stem + "-step" + step + ".off"); break;
        case Saving::Screenshot: {
            const auto [w, h] = export_pixels();
            file_dialog_.save("Save the picture of step " + step + " (" + std::to_string(w) + "x" + std::to_string(h) + ", PNG)",
                              stem + "-step" + step + ".png");
            break;
        }
        case Saving::Animation: {
            const auto [w, h] = export_pixels();
            file_dialog_.save("Save steps " + std::to_string(animate_from_) + " to " + std::to_string(animate_to_) + " (" +
                                  std::to_string(w) + "x" + std::to_string(h) + ", " + number_text(animate_fps_, 3) +
                                  " fps, GIF)",
                              stem + "-steps" + std::to_string(animate_from_) + "-" + std::to_string(animate_to_) + ".gif");
            break;
        }
    }
}

void Viewer::save_to(const std::string& path) {
    if (!run_) return;
    const Replay& replay = *run_->replay;
    try {
        switch (saving_) {
            case Saving::Trace:
                save_trace(path, replay, run_->options);
                notify("wrote " + path + ": the run's " + std::to_string(replay.points().size()) + " points and " +
                           std::to_string(replay.log().size()) + " events",
                       false);
                break;
            case Saving::Points:
                save_points(path, replay, saving_points_, run_->options.input_dimension);
                notify("wrote " + path + ": " + saving_what_ + " (" + std::to_string(saving_points_.size()) + ")", false);
                break;
            case Saving::Screenshot: {
                const auto [w, h] = export_pixels();
                std::string error;
                if (!write_png(path, picture(w, h), &error)) throw WriteError(error);
                notify("wrote " + path + ": step " + std::to_string(replay.step()) + " at " + std::to_string(w) + "x" +
                           std::to_string(h),
                       false);
                break;
            }
            case Saving::Animation: {
                // Frame by frame, the replay moved through the steps and back where it stood.
                const auto [w, h] = export_pixels();
                Replay& moving = *run_->replay;
                const std::size_t stood = moving.step();
                const auto t0 = Clock::now();
                GifAnimation animation(path, w, h, animate_fps_);
                try {
                    for (int k = animate_from_; k <= animate_to_; ++k) {
                        moving.seek(static_cast<std::size_t>(k));
                        animation.add(picture(w, h));
                    }
                } catch (...) {
                    moving.seek(stood);
                    frame_dirty_ = true;
                    throw;
                }
                moving.seek(stood);
                frame_dirty_ = true;
                const std::size_t bytes = animation.finish();
                notify("wrote " + path + ": " + std::to_string(animation.frames()) + " frames at " + std::to_string(w) +
                           "x" + std::to_string(h) + ", " + std::to_string(bytes / 1024) + " KiB, in " +
                           number_text(ms_between(t0, Clock::now()) / 1000, 3) + " s",
                       false);
                break;
            }
            case Saving::Hull:
                save_hull(path, replay);
                notify("wrote " + path + ": the hull at step " + std::to_string(replay.step()) + " (" +
                           std::to_string(replay.state().face_count()) + " faces)",
                       false);
                break;
        }
    } catch (const std::exception& e) {
        notify(e.what(), true);
    }
}

// At a framebuffer scale of 1 the font's texels land on pixels one to one (no oversampling,
// glyphs snapped to pixels), so nearest sampling draws the same text as linear, for less of
// llvmpipe's time; at another scale (a HiDPI window) the text is magnified, and linear it is.
void Viewer::font_filter() {
    const ImGuiIO& io = ImGui::GetIO();
    const int want = io.DisplayFramebufferScale.x == 1.0f && io.DisplayFramebufferScale.y == 1.0f ? GL_NEAREST : GL_LINEAR;
    if (want == font_filter_) return;
    gl_.BindTexture(GL_TEXTURE_2D, static_cast<GLuint>(reinterpret_cast<std::intptr_t>(io.Fonts->TexID)));
    gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, want);
    gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, want);
    gl_.BindTexture(GL_TEXTURE_2D, 0);
    font_filter_ = want;
}

void Viewer::update_title() {
    std::string t = "hullscope";
    if (run_) {
        const Replay::State& s = run_->replay->state();
        t += " - " + run_->request.name() + " - step " + std::to_string(s.step()) + "/" +
             std::to_string(run_->replay->step_count() - 1);
        if (const Event* e = s.event()) t += " " + event_label(*e, s.dimension());
        if (player_.playing()) t += " [playing]";
        if (other_) t += " | vs " + other_->request.name() + " step " + std::to_string(other_->replay->step());
    }
    if (loader_.busy()) t += " [loading]";
    if ((message_is_error_ && message_shown()) || !first_error_.empty()) t += " [error]";
    if (t != title_) glfwSetWindowTitle(window_, t.c_str()), title_ = t;
}

}  // namespace

ViewerResult run_viewer(const ViewerOptions& options) {
    Viewer viewer(options);
    return viewer.run();
}

}  // namespace hullscope::ui
