// src/emit/hullscope_emit.h compiled as C++ and read back by hullscope's own reader: every event
// type's function writes what parse_event_stream reads into exactly those values (doubles bit
// for bit, in both number forms, NaN as null, infinities), 2-D runs get the edges' names, and
// write errors and bad arguments are reported, not ignored.
#include "hullscope_emit.h"

#include <bit>
#include <clocale>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <string>

#include <gtest/gtest.h>

#include "hullscope/event_json.hpp"

namespace hullscope {
namespace {

// Whatever `write` emits on a fresh writer, as text; `decimal` picks %.17g numbers.
template <class Fn> std::string emitted(Fn&& write, int decimal = 0) {
    char* buffer = nullptr;
    std::size_t size = 0;
    FILE* out = open_memstream(&buffer, &size);
    hse_writer w;
    hse_init(&w, out);
    w.decimal = decimal;
    write(w);
    EXPECT_EQ(hse_close(&w), 0);
    std::fclose(out);
    std::string text(buffer, size);
    std::free(buffer);
    return text;
}

const double kPoints[] = {0.1, -2, 1e300, 5e-324, -0.0, 3, 1, 1, 1, 0, 0, 1};

void header(hse_writer& w) { hse_header(&w, "test \"emit\"\n", 3, 0x1.5p-40, kPoints, 4); }

bool same_bits(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }

TEST(Emit, HeaderPointsAndToleranceReadBackExactly) {
    for (int decimal : {0, 1}) {
        const Trace t = parse_event_stream(emitted(header, decimal), "header");
        ASSERT_EQ(t.points.size(), 4u);
        for (std::size_t i = 0; i < 4; ++i) {
            EXPECT_TRUE(same_bits(t.points[i].x, kPoints[3 * i])) << i << " decimal " << decimal;
            EXPECT_TRUE(same_bits(t.points[i].y, kPoints[3 * i + 1])) << i << " decimal " << decimal;
            EXPECT_TRUE(same_bits(t.points[i].z, kPoints[3 * i + 2])) << i << " decimal " << decimal;
        }
        EXPECT_EQ(t.options.tolerance, 0x1.5p-40);
        EXPECT_EQ(t.writer_version, "test \"emit\"\n");
        EXPECT_EQ(t.input_dimension, 3);
    }
}

TEST(Emit, DecimalNumbersIgnoreTheLocalesComma) {
    // A locale with a decimal comma, where the C library has one; %.17g would write "0,5".
    if (!std::setlocale(LC_NUMERIC, "de_DE.UTF-8") && !std::setlocale(LC_NUMERIC, "fr_FR.UTF-8"))
        GTEST_SKIP() << "no locale with a decimal comma is installed";
    const std::string text = emitted([](hse_writer& w) { header(w); }, 1);
    std::setlocale(LC_NUMERIC, "C");
    const Trace t = parse_event_stream(text, "comma");
    EXPECT_TRUE(same_bits(t.points[0].x, 0.1));
}

// A stream of every event type, as one small run would write them.
void every_event(hse_writer& w) {
    header(w);
    hse_stage(&w, HSE_STAGE_SETUP, 0, "setup \"0\"");
    const int simplex[] = {0, 1, 2, 3};
    hse_simplex_search(&w, 4, simplex, 1.5, 0.25, 0x1.8p-3, 1e-9);
    hse_dimension(&w, 3, 3, HSE_FALLBACK_NONE, 1e-9, -1, nullptr);
    const int faces[] = {0, 1}, sizes[] = {3, 4}, vertices[] = {0, 1, 2, 0, 2, 3, 1};
    const double planes[] = {0, 0, 1, 0.1, 0.6, 0.8, 0, -0.0};
    hse_faces_created(&w, 2, faces, sizes, vertices, planes);
    const int moved[] = {2, 3}, to[] = {1, 0};
    hse_points_moved(&w, HSE_POINT_ASSIGNED, 2, moved, to);
    hse_points_moved(&w, HSE_POINT_VERTEX, 2, moved, nullptr);
    hse_stage(&w, HSE_STAGE_ITERATION, 1, nullptr);
    hse_extreme_point(&w, 1, 3, 0.5);
    const double seen[] = {0.5};
    hse_visible_faces(&w, 1, faces + 1, seen);
    const hse_horizon_edge edges[] = {{0, 2, 1, 0, -0.25}, {2, 0, 1, 0, NAN}};
    hse_horizon(&w, 2, edges);
    const double reference[] = {0.25, 0.5, 0.75};
    hse_inverted_face(&w, 1, reference, 0.125, 0, 0);
    const int also[] = {0};
    hse_merge(&w, 0, 1, 1, also, HSE_MERGE_INVERTED, HSE_RULE_REPAIR, INFINITY, 1e-9);
    hse_faces_changed(&w, 1, faces, sizes, vertices, planes);
    hse_faces_deleted(&w, 1, faces + 1, -1);
    const int added[] = {4};
    const double at[] = {2, 2, 2};
    hse_points_added(&w, 1, added, at);
    hse_points_removed(&w, 1, added);
    hse_stage(&w, HSE_STAGE_FINISH, 1, "finish");
    hse_done(&w, 1, 4, 1, 3, 1, 1, 1e-9);
}

TEST(Emit, EveryEventTypeReadsBackWithItsValues) {
    for (int decimal : {0, 1}) {
        const Trace t = parse_event_stream(emitted(every_event, decimal), "every");
        const auto events = t.log.events();
        ASSERT_EQ(events.size(), 18u);
        const auto& stage = std::get<StageEvent>(events[0]);
        EXPECT_EQ(stage.kind, StageKind::Setup);
        EXPECT_EQ(stage.label, "setup \"0\"");
        const auto& search = std::get<SimplexSearchEvent>(events[1]);
        EXPECT_EQ(search.points.size(), 4u);
        EXPECT_EQ(search.plane_distance, 0x1.8p-3);
        EXPECT_EQ(std::get<DimensionEvent>(events[2]).dropped_axis, -1);
        const auto& created = std::get<FacesCreatedEvent>(events[3]);
        ASSERT_EQ(created.vertices.size(), 7u);
        EXPECT_EQ(created.sizes[1], 4);
        EXPECT_EQ(created.planes[1].normal.x, 0.6);
        EXPECT_TRUE(std::signbit(created.planes[1].offset));
        const auto& assigned = std::get<PointsMovedEvent>(events[4]);
        EXPECT_EQ(assigned.status, PointStatus::Assigned);
        EXPECT_EQ(assigned.faces[0], 1);
        EXPECT_TRUE(std::get<PointsMovedEvent>(events[5]).faces.empty());
        EXPECT_EQ(std::get<StageEvent>(events[6]).kind, StageKind::Iteration);
        EXPECT_EQ(std::get<ExtremePointEvent>(events[7]).point, 3);
        EXPECT_EQ(std::get<VisibleFacesEvent>(events[8]).distances[0], 0.5);
        const auto& horizon = std::get<HorizonEvent>(events[9]);
        ASSERT_EQ(horizon.edges.size(), 2u);
        EXPECT_EQ(horizon.edges[0].outside_distance, -0.25);
        EXPECT_TRUE(std::isnan(horizon.edges[1].outside_distance));
        EXPECT_EQ(std::get<InvertedFaceEvent>(events[10]).reference.z, 0.75);
        const auto& merge = std::get<MergeEvent>(events[11]);
        EXPECT_EQ(merge.reason, MergeReason::Inverted);
        EXPECT_EQ(merge.rule, MergeRule::Repair);
        EXPECT_EQ(merge.distance, std::numeric_limits<double>::infinity());
        EXPECT_EQ(merge.also_absorbed.size(), 1u);
        EXPECT_EQ(std::get<FacesChangedEvent>(events[12]).faces[0], 0);
        EXPECT_EQ(std::get<FacesDeletedEvent>(events[13]).faces[0], 1);
        EXPECT_EQ(std::get<PointsAddedEvent>(events[14]).positions[0].y, 2);
        EXPECT_EQ(std::get<PointsRemovedEvent>(events[15]).points[0], 4);
        EXPECT_EQ(std::get<StageEvent>(events[16]).kind, StageKind::Finish);
        const auto& done = std::get<DoneEvent>(events[17]);
        EXPECT_EQ(done.inverted_repairs, 1);
    }
}

TEST(Emit, TwoDimensionalRunsNameEdges) {
    const std::string text = emitted([](hse_writer& w) {
        header(w);
        const double normal[] = {0, 0, 1};
        hse_dimension(&w, 2, 3, HSE_FALLBACK_POLYGON, 0, 2, normal);
        const int faces[] = {0}, sizes[] = {2}, vertices[] = {0, 1};
        const double planes[] = {0, -1, 0, 2};
        hse_faces_created(&w, 1, faces, sizes, vertices, planes);
        hse_faces_deleted(&w, 1, faces, -1);
    });
    EXPECT_NE(text.find("\"type\":\"edges_created\""), std::string::npos) << text;
    EXPECT_NE(text.find("\"type\":\"edges_deleted\""), std::string::npos) << text;
    const Trace t = parse_event_stream(text, "flat");
    EXPECT_EQ(t.log.size(), 3u);
}

TEST(Emit, BadArgumentsAreRefusedAndNothingFollows) {
    char* buffer = nullptr;
    std::size_t size = 0;
    FILE* out = open_memstream(&buffer, &size);
    hse_writer w;
    hse_init(&w, out);
    header(w);
    const int faces[] = {0}, sizes[] = {1}, vertices[] = {0};
    const double planes[] = {0, 0, 1, 0};
    EXPECT_EQ(hse_faces_created(&w, 1, faces, sizes, vertices, planes), HSE_EARG);
    EXPECT_EQ(hse_stage(&w, HSE_STAGE_STEP, 1, "after"), HSE_EARG);
    EXPECT_EQ(hse_close(&w), HSE_EARG);
    std::fclose(out);
    const std::string text(buffer, size);
    std::free(buffer);
    EXPECT_EQ(text.find("faces_created"), std::string::npos);
    EXPECT_EQ(text.find("after"), std::string::npos);
}

TEST(Emit, WriteErrorsAreKept) {
    FILE* full = std::fopen("/dev/full", "w");
    if (!full) GTEST_SKIP() << "no /dev/full";
    std::setvbuf(full, nullptr, _IONBF, 0);  // every write reaches the device, and fails
    hse_writer w;
    hse_init(&w, full);
    EXPECT_EQ(hse_stage(&w, HSE_STAGE_SETUP, 0, "setup"), HSE_EWRITE);
    EXPECT_EQ(w.saved_errno, ENOSPC);
    EXPECT_EQ(hse_close(&w), HSE_EWRITE);
    std::fclose(full);
}

}  // namespace
}  // namespace hullscope
