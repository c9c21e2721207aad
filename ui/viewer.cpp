// The window: GLFW's loop, routing each frame and each input to the parts of the viewer
// (session.hpp says what they share), the menu bar, the status bar and the panels' layout.
//
// Index:
//   Viewer            the parts and the window's own state
//   Input callbacks   keys held across frames for ImGui 1.86
//   run()             the window's life: open, loop, statistics, close
//   Keys              shortcuts, routed to the part they belong to
//   Layout            panels around the view, the menu bar, the status bar, dialogs
#include "viewer.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iostream>
#include <optional>

#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>
#include <nlohmann/json.hpp>

#include "hullscope/gl_api.hpp"
#include "hullscope/imgui_gl.hpp"
#include "hullscope/output_file.hpp"
#include "hullscope/renderer.hpp"

#include "compare_view.hpp"
#include "edit_panel.hpp"
#include "event_list.hpp"
#include "glfw_loader.h"
#include "inspector_panel.hpp"
#include "presentation.hpp"
#include "query_panel.hpp"
#include "run_export.hpp"
#include "run_panel.hpp"
#include "saving.hpp"
#include "scene_view.hpp"
#include "session.hpp"
#include "timeline_panel.hpp"
#include "widgets.hpp"

namespace hullscope::ui {

namespace {

// Median, 95th percentile and maximum of a sample, for the statistics file.
nlohmann::ordered_json summary(std::vector<double> v) {
    if (v.empty()) return {{"count", 0}};
    std::sort(v.begin(), v.end());
    auto at = [&](double q) { return v[std::min(v.size() - 1, static_cast<std::size_t>(q * static_cast<double>(v.size())))]; };
    auto r2 = [](double x) { return std::round(x * 100) / 100; };
    return {{"count", v.size()}, {"median_ms", r2(at(0.5))}, {"p95_ms", r2(at(0.95))}, {"max_ms", r2(v.back())}};
}

// Panel sizes at a UI scale of 1, in pixels.
// The side panels give way on a small window or at a large scale: at most a quarter of it each.
constexpr float kLeftWidth = 340, kRightWidth = 380, kStatusHeight = 26;

// ---------------------------------------------------------------------------------------------
// Viewer

class Viewer {
public:
    explicit Viewer(const ViewerOptions& options)
        : options_(options), run_panel_(options.run), presentation_(options.present, options.ui_scale) {}
    ViewerResult run();

private:
    void frame(double dt);
    void poll();
    void keys();
    bool window_key(int key, int mods);
    void panels();
    void normal_layout(float menu_h);
    void split_for_compare();
    void menu_bar();
    void side_panel();
    void status_bar();
    void progress_overlay();
    void quit_dialog();
    void dialog();
    void draw_views();
    void update_title();
    void font_filter();
    void close();

    const ViewerOptions& options_;
    GLFWwindow* window_ = nullptr;
    GlApi gl_;

    // The parts.
    Session session_;
    TimelinePanel timeline_;
    EventList events_;
    InspectorPanel inspector_;
    BreakpointsPanel breakpoints_;
    RunPanel run_panel_;
    QueryPanel query_;
    EditPanel edit_;
    std::optional<SceneView> view_;  // made once the window's GL is loaded
    CompareView compare_;
    Saver saver_;
    Presentation presentation_;

    std::string title_;
    std::vector<std::string> dropped_;
    int font_filter_ = 0;  // the font texture's filter now (0: ImGui's own, linear)
    bool first_installed_ = false;
    std::vector<RunRequest> lectures_;  // File > Open a lecture's, once opened

    // Statistics for --stats.
    std::vector<double> frame_ms_, idle_ms_, moving_redraw_ms_, still_redraw_ms_, key_to_frame_ms_;
    // Edit mode: frames while a point is held, and those of them in which it moved (its hull
    // built and drawn again).
    std::vector<double> edit_drag_ms_, edit_move_ms_;
    std::optional<Clock::time_point> key_at_;
    double last_frame_ms_ = 0;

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

// ---------------------------------------------------------------------------------------------
// Input callbacks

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

// ---------------------------------------------------------------------------------------------
// run()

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
        view_.emplace(gl_, options_.samples, options_.camera_json);

        IMGUI_CHECKVERSION();
        ImGuiContext* context = ImGui::CreateContext();
        ImGui::SetCurrentContext(context);
        ImGui::GetIO().IniFilename = nullptr;  // the layout is fixed; nothing to save beside the user's files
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
        presentation_.start(window_, *view_);  // the fonts at the scale asked, the theme, fullscreen

        session_.breaks = options_.breaks;
        session_.granularity = options_.granularity;
        session_.player.set_speed(options_.speed);
        session_.loader.start(options_.run);
        if (!options_.compare_path.empty()) compare_.start(options_.compare_path);

        const Clock::time_point started = Clock::now();
        Clock::time_point last = started;
        bool quit_planned = false;
        while (!glfwWindowShouldClose(window_)) {
            // Sleep while nothing moves; wake for input, play, a build under way, or a message.
            const bool busy = session_.player.playing() || session_.loader.busy() || session_.checker.busy() ||
                              run_panel_.busy() || compare_.busy() || !session_.checker_applied ||
                              session_.frame_dirty || session_.view_dirty || session_.save_asked.has_value() ||
                              view_->busy() || options_.quit_after > 0;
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
            frame(dt);
            const Clock::time_point t1 = Clock::now();
            last_frame_ms_ = ms_between(t0, t1);
            frame_ms_.push_back(last_frame_ms_);
            if (edit_.dragging_point()) edit_drag_ms_.push_back(last_frame_ms_);
            if (edit_.take_moved()) edit_move_ms_.push_back(last_frame_ms_);
            (!view_->redrawn() ? idle_ms_ : view_->redrawn_moving() ? moving_redraw_ms_ : still_redraw_ms_)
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
        const LoadedRun* r = session_.run ? &*session_.run : nullptr;
        nlohmann::ordered_json j = {{"run", r ? r->request.name() : ""},
                                    {"points", r && r->replay ? r->replay->points().size() : 0},
                                    {"step", r && r->replay ? r->replay->step() : 0},
                                    {"renderer", view_ ? gl_renderer_string(gl_) : ""},
                                    {"view", {view_ ? static_cast<int>(view_->viewport().w) : 0,
                                              view_ ? static_cast<int>(view_->viewport().h) : 0}},
                                    {"still_samples", view_ ? view_->still_samples() : 0},
                                    {"ui_scale", presentation_.scale()},
                                    {"frames", summary(frame_ms_)},
                                    {"idle_frames", summary(idle_ms_)},
                                    {"moving_redraws", summary(moving_redraw_ms_)},
                                    {"still_redraws", summary(still_redraw_ms_)},
                                    {"scene_builds", summary(view_ ? view_->scene_build_ms() : std::vector<double>{})},
                                    {"key_to_frame", summary(key_to_frame_ms_)},
                                    {"edit_drag_frames", summary(edit_drag_ms_)},
                                    {"edit_move_frames", summary(edit_move_ms_)},
                                    {"edit_hull_builds", summary(edit_.preview_ms())},
                                    {"edit_commits", summary(edit_.commit_ms())}};
        try {
            OutputFile out(options_.stats_path);
            out.write(j.dump(2) + '\n');
            out.commit();
        } catch (const WriteError& e) {
            std::cerr << "hullscope view: " << e.what() << '\n';
            result = ViewerResult::Failed;
        }
    }
    close();
    if (result == ViewerResult::Closed && !session_.run && !session_.first_error.empty()) result = ViewerResult::NoRun;
    return result;
}

// One frame: what finished in the background, the keys, play, the panels, the views.
void Viewer::frame(double dt) {
    poll();
    presentation_.before_frame(session_, *view_);  // a new scale rebuilds the font atlas, before the frame uses it
    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    font_filter();
    ImGui::NewFrame();
    keys();
    timeline_.play_frame(session_, dt);
    panels();
    view_->input(session_, query_, edit_);
    ImGui::Render();
    draw_views();
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    glfwSwapBuffers(window_);
}
void Viewer::poll() {
    for (std::string path : std::exchange(dropped_, {})) session_.open_path(path);
    if (session_.poll_loader(first_installed_ ? std::nullopt : options_.step) && !first_installed_) {
        first_installed_ = true;
        if (options_.play) session_.start_play();
    }
    run_panel_.poll(session_);
    compare_.poll(session_);
    edit_.poll(session_);
    session_.refresh_checker();
    if (session_.save_asked) saver_.ask(session_, *view_, std::move(*std::exchange(session_.save_asked, std::nullopt)));
}

void Viewer::draw_views() {
    int fw = 0, fh = 0;
    glfwGetFramebufferSize(window_, &fw, &fh);
    gl_.BindFramebuffer(GL_FRAMEBUFFER, 0);
    gl_.Viewport(0, 0, fw, fh);
    const ImVec4 bg = presentation_.window_background();
    gl_.ClearColor(bg.x, bg.y, bg.z, 1.0f);
    gl_.Clear(GL_COLOR_BUFFER_BIT);
    ExtraMarks marks = compare_.divergence_marks(session_, false);
    const ExtraMarks& edit_marks = edit_.marks();
    marks.points.insert(marks.points.end(), edit_marks.points.begin(), edit_marks.points.end());
    marks.lines.insert(marks.lines.end(), edit_marks.lines.begin(), edit_marks.lines.end());
    marks.legend.insert(marks.legend.end(), edit_marks.legend.begin(), edit_marks.legend.end());
    const bool moving = view_->draw(session_, marks, fh);
    if (compare_.active()) {
        const float h = view_->viewport().h * ImGui::GetIO().DisplayFramebufferScale.y;
        compare_.draw(session_, *view_, moving, static_cast<int>(h), fh);
    }
    gl_.BindFramebuffer(GL_FRAMEBUFFER, 0);
    gl_.Viewport(0, 0, fw, fh);
}

// GL objects go while the context is current.
void Viewer::close() {
    compare_.stop(session_);
    view_.reset();
    glfwDestroyWindow(window_);
    glfwTerminate();
}

// ---------------------------------------------------------------------------------------------
// Keys

void Viewer::keys() {
    const std::vector<KeyPress> presses = std::exchange(key_queue_, {});
    ImGuiIO& io = ImGui::GetIO();
    if (session_.dialog.shown()) return;  // its own keys
    for (const KeyPress& k : presses) {
        if (session_.quit_asked) {  // the question's keys only
            if (k.key == GLFW_KEY_ENTER || k.key == GLFW_KEY_KP_ENTER) glfwSetWindowShouldClose(window_, GLFW_TRUE);
            if (k.key == GLFW_KEY_ESCAPE || k.key == GLFW_KEY_ENTER || k.key == GLFW_KEY_KP_ENTER) session_.quit_asked = false;
            continue;
        }
        const bool ctrl = (k.mods & GLFW_MOD_CONTROL) != 0;
        if (ctrl && k.key == GLFW_KEY_Q) {
            window_key(k.key, k.mods);
            continue;
        }
        // Typing in a field: only a presenter's clicker (PageUp, PageDown) still steps.
        const bool clicker = k.key == GLFW_KEY_PAGE_UP || k.key == GLFW_KEY_PAGE_DOWN;
        if (io.WantTextInput && !clicker) continue;
        if (edit_.key(session_, k.key, k.mods)) continue;  // edit mode's Delete, Ctrl+Z, Ctrl+Y
        if (window_key(k.key, k.mods) || ctrl) continue;
        if (k.key == GLFW_KEY_E && session_.run && !presentation_.active()) {
            edit_.toggle(session_);
            continue;
        }
        if (presentation_.key(k.key) || !session_.run) continue;
        const std::size_t before = session_.run->replay->step();
        if (k.key == GLFW_KEY_F) {
            if (!view_->focus_selection(session_)) view_->fit(session_);
        } else {
            timeline_.key(session_, k.key);
        }
        if (session_.run->replay->step() != before) key_at_ = session_.last_motion = Clock::now();
    }
}

// The window's own shortcuts (Ctrl+ ...); true when `key` was one.
bool Viewer::window_key(int key, int mods) {
    if ((mods & GLFW_MOD_CONTROL) == 0) return false;
    switch (key) {
        case GLFW_KEY_Q:
            if (session_.run) session_.quit_asked = true;
            else glfwSetWindowShouldClose(window_, GLFW_TRUE);
            return true;
        case GLFW_KEY_O: session_.ask_open(); return true;
        case GLFW_KEY_S: session_.ask_save(Saving::Trace); return true;
        case GLFW_KEY_E: session_.ask_save(Saving::Hull); return true;
        default: return false;
    }
}

// ---------------------------------------------------------------------------------------------
// Layout

void Viewer::panels() {
    if (presentation_.active()) {
        query_.close();  // its tab is not shown: clicks pick again, its marks go
        presentation_.layout(session_, timeline_, *view_, [&] { split_for_compare(); });
    } else {
        menu_bar();
        normal_layout(ImGui::GetFrameHeight());
        const Viewport& v = view_->viewport();
        edit_.window(session_, v.x, v.y, v.w);
    }
    query_.refresh(session_, view_->frame_options().extra);
    progress_overlay();
    quit_dialog();
    dialog();
    presentation_.glossary();
}

// While comparing, the view's place is shared: the left half this run's, the right the other's.
// Before any panel is drawn, so that a fit from a panel frames the half.
void Viewer::split_for_compare() {
    if (!compare_.active()) return;
    Viewport v = view_->viewport();
    const float half = std::floor((v.w - 4) / 2);
    compare_.set_viewport({v.x + half + 4, v.y, v.w - half - 4, v.h});
    v.w = half;
    view_->set_viewport(v);
}

// Events on the left, the tabs on the right, the timeline under the view, the status bar.
void Viewer::normal_layout(float menu_h) {
    const ImGuiViewport* vp = ImGui::GetMainViewport();
    const float k = presentation_.scale();
    const float left = std::min(kLeftWidth * k, vp->Size.x / 4), right = std::min(kRightWidth * k, vp->Size.x / 4),
                timeline_h = TimelinePanel::height(), status_h = kStatusHeight * k;
    view_->set_viewport({left, menu_h, std::max(64.0f, vp->Size.x - left - right),
                         std::max(64.0f, vp->Size.y - menu_h - timeline_h - status_h)});
    const float centre_w = view_->viewport().w;  // the timeline's, under both views when comparing
    split_for_compare();
    const ImGuiWindowFlags fixed = kFixedPanel;
    ImGui::SetNextWindowPos(ImVec2(0, menu_h));
    ImGui::SetNextWindowSize(ImVec2(left, vp->Size.y - menu_h - status_h));
    if (ImGui::Begin("Events", nullptr, fixed)) events_.draw(session_);
    ImGui::End();
    ImGui::SetNextWindowPos(ImVec2(vp->Size.x - right, menu_h));
    ImGui::SetNextWindowSize(ImVec2(right, vp->Size.y - menu_h - status_h));
    if (ImGui::Begin("##side", nullptr, fixed | ImGuiWindowFlags_NoTitleBar)) side_panel();
    ImGui::End();
    ImGui::SetNextWindowPos(ImVec2(left, vp->Size.y - status_h - timeline_h));
    ImGui::SetNextWindowSize(ImVec2(centre_w, timeline_h));
    if (ImGui::Begin("Timeline", nullptr, fixed | ImGuiWindowFlags_NoTitleBar)) timeline_.draw(session_);
    ImGui::End();
    ImGui::SetNextWindowPos(ImVec2(0, vp->Size.y - status_h));
    ImGui::SetNextWindowSize(ImVec2(vp->Size.x, status_h));
    ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(8 * k, 4 * k));
    if (ImGui::Begin("##status", nullptr, fixed | ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoScrollbar))
        status_bar();
    ImGui::End();
    ImGui::PopStyleVar();
}

void Viewer::menu_bar() {
    if (!ImGui::BeginMainMenuBar()) return;
    const bool has_run = session_.run.has_value();
    if (ImGui::BeginMenu("File")) {
        if (ImGui::MenuItem("Open...", "Ctrl+O")) session_.ask_open();
        if (ImGui::MenuItem("Compare with a run...", nullptr, false, has_run)) session_.ask_compare();
        if (ImGui::MenuItem("Stop comparing", nullptr, false, compare_.active())) compare_.stop(session_);
        if (ImGui::MenuItem("Open the demo")) session_.loader.start(RunRequest{});
        if (ImGui::BeginMenu("Open a lecture")) {
            if (lectures_.empty())  // made once: a lecture's points come from a search of builds
                for (std::string_view name : gen::lecture_names())
                    if (std::optional<RunRequest> lecture = lecture_request(name)) lectures_.push_back(std::move(*lecture));
            for (const RunRequest& lecture : lectures_) {
                if (ImGui::MenuItem(lecture.label.c_str())) {
                    session_.loader.start(lecture);
                    session_.granularity = Granularity::Decisions;
                    presentation_.set_active(true);
                }
            }
            ImGui::EndMenu();
        }
        if (ImGui::MenuItem("Screenshot...", nullptr, false, has_run)) session_.ask_save(Saving::Screenshot);
        ImGui::Separator();
        if (ImGui::MenuItem("Save the run as a trace...", "Ctrl+S", false, has_run)) session_.ask_save(Saving::Trace);
        if (ImGui::MenuItem("Save the points...", nullptr, false, has_run))
            session_.ask_save(Saving::Points, chosen_points(*session_.run->replay, PointChoice::All), "all the points");
        if (ImGui::MenuItem("Save the hull at this step...", "Ctrl+E", false, has_run)) session_.ask_save(Saving::Hull);
        ImGui::Separator();
        if (ImGui::MenuItem("Quit", "Ctrl+Q")) {
            if (has_run) session_.quit_asked = true;
            else glfwSetWindowShouldClose(window_, GLFW_TRUE);
        }
        ImGui::EndMenu();
    }
    if (ImGui::BeginMenu("View")) {
        if (ImGui::MenuItem("Fit to the points")) view_->fit(session_);
        if (ImGui::MenuItem("Focus on the selection", "F", false,
                            session_.selected_point >= 0 || session_.selected_face >= 0))
            view_->focus_selection(session_);
        if (ImGui::MenuItem("Orthographic", nullptr, view_->camera().orthographic))
            view_->toggle_orthographic(session_), session_.view_dirty = true;
        if (ImGui::MenuItem("Caption and legend", nullptr, view_->show_overlay()))
            view_->show_overlay() = !view_->show_overlay(), session_.view_dirty = true;
        ImGui::Separator();
        presentation_.menu();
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
            "P          presentation mode (fullscreen, large text, notes)\n"
            "+ / -      the text larger / smaller (1x to 3x)\n"
            "F1         the glossary of the algorithm's terms\n"
            "Ctrl+O     open a file (or drop one on the window)\n"
            "Ctrl+S     save the run as a trace\n"
            "Ctrl+E     save the hull at this step (.off, .obj, .json, .hull)\n"
            "Ctrl+Q     quit (asks when a run is shown; Esc only closes dialogs)\n"
            "E          edit mode: click adds a point, drag moves one, Delete removes\n"
            "           the selected one, Ctrl+Z / Ctrl+Y step back over an edit / on\n\n"
            "Left drag: orbit   right or middle drag: pan   wheel: zoom at the cursor\n"
            "Click a point or a face to inspect it; double-click to focus on it.");
        ImGui::EndMenu();
    }
    edit_.menu(session_);
    ImGui::EndMainMenuBar();
}

void Viewer::side_panel() {
    if (!ImGui::BeginTabBar("tabs")) return;
    const ImGuiTabItemFlags inspect_flags = session_.open_inspector ? ImGuiTabItemFlags_SetSelected : 0;
    session_.open_inspector = false;
    if (ImGui::BeginTabItem("Inspect", nullptr, inspect_flags)) inspector_.draw(session_), ImGui::EndTabItem();
    if (ImGui::BeginTabItem("Breakpoints")) breakpoints_.draw(session_), ImGui::EndTabItem();
    if (ImGui::BeginTabItem("Run")) {
        run_panel_.draw(session_);
        if (session_.run) compare_.section(session_);
        ImGui::EndTabItem();
    }
    if (ImGui::BeginTabItem("Display")) {
        view_->display_tab(session_);
        saver_.export_section(session_);
        ImGui::EndTabItem();
    }
    if (ImGui::BeginTabItem("Camera")) view_->camera_tab(session_), ImGui::EndTabItem();
    query_.tab(session_);
    ImGui::EndTabBar();
}

void Viewer::status_bar() {
    if (session_.run) {
        const Replay::State& s = session_.run->replay->state();
        ImGui::Text("step %zu / %zu", s.step(), session_.run->replay->step_count() - 1);
        ImGui::SameLine();
        ImGui::TextDisabled("|");
        ImGui::SameLine();
        ImGui::Text("%s", s.event() ? event_label(*s.event(), s.dimension()).c_str() : "start");
        ImGui::SameLine();
        ImGui::TextDisabled("| iteration %d | %zu points | %zu %s | %zu hull vertices | frame %.1f ms (scene %.1f, view %.1f)",
                            s.iteration(), s.point_count(), view_->face_count(), s.dimension() == 2 ? "edges" : "faces",
                            view_->vertex_count(), last_frame_ms_, view_->frame_build_ms(), view_->view_draw_ms());
        ImGui::SameLine();
    }
    if (session_.message_shown()) {
        ImGui::TextDisabled("|");
        ImGui::SameLine();
        if (session_.message_is_error) ImGui::TextColored(kErrorText, "%s", session_.message.c_str());
        else ImGui::TextUnformatted(session_.message.c_str());
    }
}

void Viewer::progress_overlay() {
    if (!session_.loader.busy()) return;
    const Viewport& v = view_->viewport();
    ImGui::SetNextWindowPos(ImVec2(v.x + v.w * 0.5f, v.y + em(40)), ImGuiCond_Always, ImVec2(0.5f, 0));
    ImGui::SetNextWindowSize(ImVec2(24 * ImGui::GetFontSize(), 0));
    if (ImGui::Begin("##progress", nullptr,
                     ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings |
                         ImGuiWindowFlags_NoFocusOnAppearing)) {
        const float p = session_.loader.progress();
        const std::string stage = session_.loader.stage();
        if (p >= 0) ImGui::ProgressBar(p, ImVec2(-1, 0), (stage + " " + std::to_string(static_cast<int>(p * 100)) + "%").c_str());
        else ImGui::ProgressBar(static_cast<float>(std::fmod(ImGui::GetTime() * 0.5, 1.0)), ImVec2(-1, 0),
                                (stage + "...").c_str());
    }
    ImGui::End();
}

// Quit? (Ctrl+Q with a run shown): Enter or the button quits, Esc or Cancel stays.
void Viewer::quit_dialog() {
    bool& asked = session_.quit_asked;
    if (asked && !ImGui::IsPopupOpen("Quit hullscope?")) ImGui::OpenPopup("Quit hullscope?");
    if (!ImGui::BeginPopupModal("Quit hullscope?", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
    ImGui::Text("Close the window? The run shown is kept only if saved (File > Save the run as a trace).");
    if (ImGui::Button("Quit (Enter)")) glfwSetWindowShouldClose(window_, GLFW_TRUE), asked = false;
    ImGui::SameLine();
    if (ImGui::Button("Cancel (Esc)")) asked = false;
    if (!asked) ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
}

// The file dialog, for whichever part opened it.
void Viewer::dialog() {
    std::optional<std::string> path = session_.dialog.draw();
    if (!path) return;
    if (session_.dialog.saving()) saver_.save_to(session_, *view_, *path);
    else if (session_.dialog_purpose == DialogPurpose::Compare) compare_.start(*path);
    else if (session_.dialog_purpose == DialogPurpose::Merge) session_.merge_asked = *path;
    else session_.open_path(*path);
}

// At a framebuffer scale of 1 the font's texels land on pixels one to one (no oversampling,
// glyphs snapped to pixels), so nearest sampling draws the same text as linear, for less of
// llvmpipe's time; at another scale (a HiDPI window) the text is magnified, and linear it is.
// A rebuilt atlas is a new texture, with ImGui's own filter.
void Viewer::font_filter() {
    const ImGuiIO& io = ImGui::GetIO();
    const int want = io.DisplayFramebufferScale.x == 1.0f && io.DisplayFramebufferScale.y == 1.0f ? GL_NEAREST : GL_LINEAR;
    if (presentation_.take_atlas_rebuilt()) font_filter_ = 0;
    if (want == font_filter_) return;
    gl_.BindTexture(GL_TEXTURE_2D, static_cast<GLuint>(reinterpret_cast<std::intptr_t>(io.Fonts->TexID)));
    gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, want);
    gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, want);
    gl_.BindTexture(GL_TEXTURE_2D, 0);
    font_filter_ = want;
}

void Viewer::update_title() {
    std::string t = "hullscope";
    if (session_.run) {
        const Replay::State& s = session_.run->replay->state();
        t += " - " + session_.run->request.name() + " - step " + std::to_string(s.step()) + "/" +
             std::to_string(session_.run->replay->step_count() - 1);
        if (const Event* e = s.event()) t += " " + event_label(*e, s.dimension());
        if (session_.player.playing()) t += " [playing]";
        if (const std::string* other = compare_.name())
            t += " | vs " + *other + " step " + std::to_string(compare_.step());
    }
    if (presentation_.active()) t += " [presenting]";
    if (session_.loader.busy()) t += " [loading]";
    if ((session_.message_is_error && session_.message_shown()) || !session_.first_error.empty()) t += " [error]";
    if (t != title_) glfwSetWindowTitle(window_, t.c_str()), title_ = t;
}

}  // namespace

ViewerResult run_viewer(const ViewerOptions& options) {
    Viewer viewer(options);
    return viewer.run();
}

}  // namespace hullscope::ui
