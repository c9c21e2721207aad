#include "hullscope/events.hpp"

#include "hullscope/text.hpp"

#include <algorithm>
#include <cstring>
#include <iterator>
#include <string>

namespace hullscope {


std::span<const std::string_view> event_type_names() {
    static constexpr std::string_view names[] = {
        "dimension", "initial_simplex", "extreme_point", "visible_faces", "horizon", "new_faces",
        "merge", "inverted_face", "points_reassigned", "points_discarded", "points_coplanar", "done"};
    static_assert(std::size(names) == std::variant_size_v<Event>);
    return names;
}

std::string_view event_type_name(const Event& event) { return event_type_names()[event.index()]; }

std::string describe_event(const Event& event) {
    return std::visit(
        Overloaded{
            [](const DimensionEvent& e) {
                std::string s = "affine dimension " + std::to_string(e.dimension) + " of a " +
                                std::to_string(e.input_dimension) + "-D input";
                if (e.fallback != Fallback::None) s += ": fallback to " + std::string(fallback_name(e.fallback));
                return s;
            },
            [](const InitialSimplexEvent& e) {
                std::string s = "initial simplex on points";
                for (int p : e.points) {
                    s += ' ';  // appended apart: GCC 12 warns falsely (-Wrestrict) on " " + string
                    s += std::to_string(p);
                }
                return s + ": " + plural(e.faces.size(), "face", "faces");
            },
            [](const ExtremePointEvent& e) {
                return "EP = point " + std::to_string(e.point) + ", " + number_text(e.distance) + " above face " +
                       std::to_string(e.face);
            },
            [](const VisibleFacesEvent& e) { return plural(e.faces.size(), "face sees", "faces see") + " EP"; },
            [](const HorizonEvent& e) {
                return "horizon of " + plural(e.edges.size(), "edge", "edges") + ", counter-clockwise seen from EP";
            },
            [](const NewFacesEvent& e) {
                return "cone of " + plural(e.faces.size(), "new face", "new faces") + " at apex " +
                       std::to_string(e.apex) + "; " + plural(e.deleted_faces.size(), "face", "faces") +
                       " deleted";
            },
            [](const MergeEvent& e) {
                std::string s = "face " + std::to_string(e.face) + " absorbs " + std::to_string(e.absorbed);
                for (int f : e.also_absorbed) s += " + " + std::to_string(f);
                return s + " (" + std::string(merge_reason_name(e.reason)) + "): distance " + number_text(e.distance) +
                       " vs tolerance " + number_text(e.tolerance);
            },
            [](const InvertedFaceEvent& e) {
                return "face " + std::to_string(e.face) + " inverted (reference distance " +
                       number_text(e.reference_distance) + ", area " + number_text(e.area) + "): merge into " +
                       std::to_string(e.neighbor);
            },
            [](const PointsReassignedEvent& e) {
                return plural(e.points.size(), "point", "points") + " moved to new conflict lists";
            },
            [](const PointsDiscardedEvent& e) {
                return plural(e.points.size(), "point", "points") + " inside the hull, discarded";
            },
            [](const PointsCoplanarEvent& e) {
                return plural(e.points.size(), "point", "points") + " coplanar with a face";
            },
            [](const DoneEvent& e) {
                return "done: " + std::to_string(e.vertices) + " vertices, " + std::to_string(e.faces) +
                       " faces, " + std::to_string(e.merges) + " merges, " +
                       std::to_string(e.inverted_repairs) + " repairs";
            },
        },
        event);
}

std::string_view merge_reason_name(MergeReason reason) {
    switch (reason) {
        case MergeReason::Coplanar: return "coplanar";
        case MergeReason::Concave: return "concave";
        case MergeReason::Inverted: return "inverted";
    }
    return "unknown";
}

std::string_view fallback_name(Fallback fallback) {
    switch (fallback) {
        case Fallback::None: return "none";
        case Fallback::Polygon: return "polygon";
        case Fallback::Segment: return "segment";
        case Fallback::Point: return "point";
    }
    return "unknown";
}

// Blocks of raw bytes that never move once allocated; a span is kept whole inside one block.
// Not zeroed (for_overwrite): every byte handed out is written by the copy at once, and zeroing
// first doubled the memory traffic of a 10^6-point run's first, 8 MB, reassignment event.
struct EventLog::Arena {
    static constexpr std::size_t kBlock = 1 << 20;
    std::vector<std::unique_ptr<std::byte[]>> blocks;  // the last one is being filled
    std::vector<std::unique_ptr<std::byte[]>> large;   // spans bigger than a block, one each
    std::size_t used = kBlock;

    void* allocate(std::size_t bytes) {
        bytes = (bytes + 15) & ~std::size_t(15);
        if (bytes > kBlock) {
            large.push_back(std::make_unique_for_overwrite<std::byte[]>(bytes));
            return large.back().get();
        }
        if (used + bytes > kBlock) {
            blocks.push_back(std::make_unique_for_overwrite<std::byte[]>(kBlock));
            used = 0;
        }
        void* p = blocks.back().get() + used;
        used += bytes;
        return p;
    }
};

EventLog::EventLog() : arena_(std::make_unique<Arena>()) {}
EventLog::~EventLog() = default;
EventLog::EventLog(EventLog&&) noexcept = default;
EventLog& EventLog::operator=(EventLog&&) noexcept = default;

void EventLog::clear() {
    blocks_.clear();
    count_ = 0;
    arena_ = std::make_unique<Arena>();
}

template <class T> std::span<const T> EventLog::keep(std::span<const T> data) {
    if (data.empty()) return {};
    T* copy = static_cast<T*>(arena_->allocate(data.size_bytes()));
    std::memcpy(static_cast<void*>(copy), data.data(), data.size_bytes());
    return {copy, data.size()};
}

void EventLog::on_event(const Event& event) {
    Event copy = event;
    std::visit(Overloaded{
        [&](DimensionEvent& e) { e.points = keep(e.points); },
        [&](InitialSimplexEvent& e) {
            e.points = keep(e.points); e.faces = keep(e.faces);
            e.face_vertices = keep(e.face_vertices);
        },
        [](ExtremePointEvent&) {},
        [&](VisibleFacesEvent& e) { e.faces = keep(e.faces); e.distances = keep(e.distances); },
        [&](HorizonEvent& e) { e.edges = keep(e.edges); },
        [&](NewFacesEvent& e) {
            e.faces = keep(e.faces); e.face_vertices = keep(e.face_vertices);
            e.deleted_faces = keep(e.deleted_faces); e.removed_vertices = keep(e.removed_vertices);
        },
        [&](MergeEvent& e) {
            e.also_absorbed = keep(e.also_absorbed); e.polygon = keep(e.polygon);
            e.removed_vertices = keep(e.removed_vertices); },
        [](InvertedFaceEvent&) {},
        [&](PointsReassignedEvent& e) { e.points = keep(e.points); e.faces = keep(e.faces); },
        [&](PointsDiscardedEvent& e) { e.points = keep(e.points); },
        [&](PointsCoplanarEvent& e) { e.points = keep(e.points); e.faces = keep(e.faces); },
        [](DoneEvent&) {},
    }, copy);
    if ((count_ & (kBlockSize - 1)) == 0) {
        blocks_.emplace_back();
        blocks_.back().reserve(kBlockSize);
    }
    blocks_.back().push_back(copy);
    ++count_;
}

}  // namespace hullscope
