#include "hullscope/events.hpp"

#include <algorithm>
#include <cstring>

namespace hullscope {

namespace {
}  // namespace

std::string_view event_type_name(const Event& event) {
    return std::visit(Overloaded{
        [](const DimensionEvent&) { return std::string_view("dimension"); },
        [](const InitialSimplexEvent&) { return std::string_view("initial_simplex"); },
        [](const ExtremePointEvent&) { return std::string_view("extreme_point"); },
        [](const VisibleFacesEvent&) { return std::string_view("visible_faces"); },
        [](const HorizonEvent&) { return std::string_view("horizon"); },
        [](const NewFacesEvent&) { return std::string_view("new_faces"); },
        [](const MergeEvent&) { return std::string_view("merge"); },
        [](const InvertedFaceEvent&) { return std::string_view("inverted_face"); },
        [](const PointsReassignedEvent&) { return std::string_view("points_reassigned"); },
        [](const PointsDiscardedEvent&) { return std::string_view("points_discarded"); },
        [](const PointsCoplanarEvent&) { return std::string_view("points_coplanar"); },
        [](const DoneEvent&) { return std::string_view("done"); },
    }, event);
}

std::string_view merge_reason_name(MergeReason reason) {
    switch (reason) {
        case MergeReason::Coplanar: return "coplanar";
        case MergeReason::Concave: return "concave";
        case MergeReason::Inverted: return "inverted";
    }
    return "unknown";
}

void PointMoves::emit(HullListener& listener, int iteration) {
    if (!assigned.empty()) {
        PointsReassignedEvent ev;
        ev.iteration = iteration;
        ev.points = assigned;
        ev.faces = assigned_to;
        listener.on_event(ev);
    }
    if (!discarded.empty()) {
        PointsDiscardedEvent ev;
        ev.iteration = iteration;
        ev.points = discarded;
        listener.on_event(ev);
    }
    if (!coplanar.empty()) {
        PointsCoplanarEvent ev;
        ev.iteration = iteration;
        ev.points = coplanar;
        ev.faces = coplanar_to;
        listener.on_event(ev);
    }
    assigned.clear();
    assigned_to.clear();
    discarded.clear();
    coplanar.clear();
    coplanar_to.clear();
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
struct EventLog::Arena {
    static constexpr std::size_t kBlock = 1 << 20;
    std::vector<std::unique_ptr<std::byte[]>> blocks;  // the last one is being filled
    std::vector<std::unique_ptr<std::byte[]>> large;   // spans bigger than a block, one each
    std::size_t used = kBlock;

    void* allocate(std::size_t bytes) {
        bytes = (bytes + 15) & ~std::size_t(15);
        if (bytes > kBlock) {
            large.push_back(std::make_unique<std::byte[]>(bytes));
            return large.back().get();
        }
        if (used + bytes > kBlock) {
            blocks.push_back(std::make_unique<std::byte[]>(kBlock));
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
