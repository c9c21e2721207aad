#include "run_panel.hpp"

#include <algorithm>
#include <cfloat>
#include <cmath>

#include <imgui.h>
#include <imgui_stdlib.h>

#include "hullscope/text.hpp"
#include "widgets.hpp"

namespace hullscope::ui {

void RunPanel::draw(Session& s) {
    section("input");
    int source = static_cast<int>(settings_.source);
    // The fourth, a reduced input's points, only while one is shown: it is made by a reduction.
    const char* sources[] = {"the demo", "a file", "a generator", "the reduced points"};
    ImGui::SetNextItemWidth(-1);
    bool changed = ImGui::Combo("##source", &source, sources, settings_.source == RunRequest::Source::Points ? 4 : 3);
    settings_.source = static_cast<RunRequest::Source>(source);
    if (settings_.source == RunRequest::Source::File) {
        ImGui::SetNextItemWidth(-em(70));
        ImGui::InputText("##path", &settings_.path);
        changed |= ImGui::IsItemDeactivatedAfterEdit();
        ImGui::SameLine();
        if (ImGui::Button("browse")) s.ask_open();
    } else if (settings_.source == RunRequest::Source::Generator) {
        const auto& kinds = gen::kinds();
        if (ImGui::BeginCombo("kind", settings_.kind.c_str())) {
            for (const gen::Kind& k : kinds)
                if (ImGui::Selectable(k.name, settings_.kind == k.name)) settings_.kind = k.name, changed = true;
            ImGui::EndCombo();
        }
        if (const gen::Kind* k = gen::find_kind(settings_.kind)) {
            // Written for gen's help: a line break and its indent become a space.
            std::string what;
            for (const char* c = k->what; *c; ++c) {
                if (*c == '\n') {
                    what += ' ';
                    while (c[1] == ' ') ++c;
                } else {
                    what += *c;
                }
            }
            text_wrapped(what);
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
    if (s.run) ImGui::Text("this run: %s", number_text(s.run->replay->state().tolerance()).c_str());
    section("vertex limit");
    int limit = settings_.max_vertices;
    if (ImGui::InputInt("max vertices", &limit, 1, 10)) settings_.max_vertices = limit <= 0 ? 0 : std::max(limit, 4);
    changed |= ImGui::IsItemDeactivatedAfterEdit();
    ImGui::TextDisabled("0: the whole hull; K >= 4: a greedy hull of K vertices");
    if (ImGui::Button("re-run", ImVec2(-1, 0)) || (changed && settings_.source != RunRequest::Source::File)) rerun(s);
    else if (changed && !settings_.path.empty()) rerun(s);
    ImGui::TextDisabled("a re-run keeps the current step where it still exists");
    if (s.run) {
        section("this run");
        const Replay& r = *s.run->replay;
        ImGui::Text("%s", s.run->request.name().c_str());
        ImGui::Text("%zu points, %zu events, %d-D", r.points().size(), r.step_count() - 1, r.state().dimension());
        if (s.run->from_trace) ImGui::TextDisabled("from a trace");
        ImGui::Text("opened in %s s", number_text(s.run->seconds).c_str());
        outside_plot(s);
        reduce_section(s);
    }
}

// The run's points shrunk to a small set that still fails, as `hullscope reduce` does, then
// opened in place of the run.
void RunPanel::reduce_section(Session& s) {
    section("reduce this input");
    text_wrapped("shrink the points to a small set that still fails, as `hullscope reduce` does, and open it");
    if (s.run->request.source == RunRequest::Source::Points && !reduce_summary_.empty())
        text_wrappedf("this run: %s", reduce_summary_.c_str());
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
        ImGui::SetNextItemWidth(em(100));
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
        const Replay& replay = *s.run->replay;
        ReduceRequest request;
        request.predicate = reduce_choice_;
        request.points.assign(replay.points().begin(), replay.points().end());
        request.dimension = s.run->options.input_dimension;
        request.options = s.run->options;
        reducing_name_ = s.run->request.name();
        reducer_.start(std::move(request));
    }
    ImGui::EndDisabled();
}

void RunPanel::poll(Session& s) {
    if (s.run && seen_serial_ != s.serial) {
        seen_serial_ = s.serial;
        settings_ = s.run->request;
        if (s.run->from_trace && !s.run->request.rebuild) settings_.tolerance = s.run->options.tolerance;
        outside_curve_ = outside_curve(*s.run->replay);
    }
    std::optional<ReduceOutcome> done = reducer_.take();
    if (!done) return;
    if (!done->error.empty()) {
        s.notify("reduce " + reducing_name_ + ": " + done->error, true);
        return;
    }
    const std::size_t kept = done->smallest.points.size();
    if (kept == 0) {
        s.notify("reduce " + reducing_name_ + ": cancelled before a smaller set was found", false);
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
    r.dimension = s.run ? s.run->options.input_dimension : 3;
    r.label = "reduced " + reducing_name_ + " (" + std::to_string(kept) + " of " + std::to_string(done->input_points) +
              " points)";
    r.keep_step = 0;
    s.loader.start(std::move(r));
}

// The farthest outside point's distance at each iteration, the current one marked in the
// overlay: where a greedy hull's error stops falling is a good vertex limit.
void RunPanel::outside_plot(const Session& s) {
    const OutsideCurve& c = outside_curve_;
    if (c.distance.empty()) return;
    section("farthest outside point, by iteration");
    const std::size_t now = c.begun_by(s.run->replay->step());
    std::string overlay;
    if (now > 0)
        overlay = "iteration " + std::to_string(now) + ", " + std::to_string(c.vertices[now - 1]) + " vertices: " +
                  number_text(c.distance[now - 1]);
    ImGui::PlotLines("##outside", c.distance.data(), static_cast<int>(c.distance.size()), 0, overlay.c_str(), 0.0f,
                     FLT_MAX, ImVec2(ImGui::GetContentRegionAvail().x, em(90)));
    hint(("from " + std::to_string(c.vertices.front()) + " to " + std::to_string(c.vertices.back() + 1) +
          " vertices; the height: the extreme point's distance above its face").c_str());
}

void RunPanel::rerun(Session& s) {
    RunRequest r = settings_;
    r.keep_step = s.run ? s.run->replay->step() : 0;
    // A trace shown with another tolerance than it was recorded with is built again.
    if (s.run && s.run->from_trace && r.source == RunRequest::Source::File)
        r.rebuild = r.tolerance != s.run->options.tolerance || r.rebuild;
    s.loader.start(r);
}

}  // namespace hullscope::ui
