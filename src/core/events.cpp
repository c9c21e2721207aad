#include "hullscope/events.hpp"

#include <algorithm>
#include <cstring>
#include <string>

#include "hullscope/big_memory.hpp"
#include "hullscope/event_fields.hpp"
#include "hullscope/text.hpp"

namespace hullscope {

// ---- names ------------------------------------------------------------------------------------

template <> std::span<const std::string_view> enum_names<Fallback>() {
    static constexpr std::string_view names[] = {"none", "polygon", "segment", "point"};
    return names;
}
template <> std::span<const std::string_view> enum_names<PointStatus>() {
    static constexpr std::string_view names[] = {"unprocessed", "assigned", "coplanar", "interior", "vertex", "removed", "outside"};
    return names;
}
template <> std::span<const std::string_view> enum_names<MergeReason>() {
    static constexpr std::string_view names[] = {"coplanar", "concave", "inverted"};
    return names;
}
template <> std::span<const std::string_view> enum_names<MergeRule>() {
    static constexpr std::string_view names[] = {"centroid", "corner", "repair"};
    return names;
}
template <> std::span<const std::string_view> enum_names<StageKind>() {
    static constexpr std::string_view names[] = {"setup", "iteration", "finish", "step"};
    return names;
}
template <> std::span<const std::string_view> enum_names<Layer>() {
    static constexpr std::string_view names[] = {"structure", "mutation", "decision"};
    return names;
}

std::span<const EventInfo> event_infos() {
    static const auto infos = []<std::size_t... I>(std::index_sequence<I...>) {
        return std::array<EventInfo, kEventTypeCount>{std::variant_alternative_t<I, Event>::info...};
    }(std::make_index_sequence<kEventTypeCount>{});
    return infos;
}

const EventInfo& event_info(const Event& event) { return event_infos()[event.index()]; }

std::string_view event_type_name(const Event& event, int dimension) {
    const EventInfo& info = event_info(event);
    return dimension == 2 ? info.name_2d : info.name;
}

int event_type_index(std::string_view name) {
    const auto infos = event_infos();
    for (std::size_t i = 0; i < infos.size(); ++i)
        if (infos[i].name == name || infos[i].name_2d == name) return static_cast<int>(i);
    return -1;
}

std::string event_type_list() {
    std::string all;
    for (const EventInfo& info : event_infos()) {
        if (!all.empty()) all += ", ";
        all += info.name;
    }
    return all;
}

// ---- captions ---------------------------------------------------------------------------------

namespace {

std::string ids(std::span<const int> v, std::size_t most = 6) {
    std::string s;
    for (std::size_t i = 0; i < v.size() && i < most; ++i) {
        if (i) s += ", ";
        s += std::to_string(v[i]);
    }
    if (v.size() > most) s += ", ...";
    return s;
}

}  // namespace

std::string stage_name(const StageEvent& stage) {
    if (!stage.label.empty()) return std::string(stage.label);
    switch (stage.kind) {
        case StageKind::Setup: return "setup";
        case StageKind::Finish: return "finish";
        case StageKind::Iteration: return "iteration " + std::to_string(stage.number);
        case StageKind::Step: break;
    }
    return "step " + std::to_string(stage.number);
}

std::string describe_event(const Event& event, int dimension) {
    const bool flat = dimension == 2;
    const char* face = flat ? "edge" : "face";
    const char* faces = flat ? "edges" : "faces";
    return std::visit(
        Overloaded{
            [](const StageEvent& e) { return stage_name(e); },
            [](const DimensionEvent& e) {
                std::string s = "affine dimension " + std::to_string(e.dimension) + " of a " +
                                std::to_string(e.input_dimension) + "-D input";
                if (e.fallback != Fallback::None) s += ": its hull is a " + std::string(enum_name(e.fallback));
                return s + ", tolerance " + number_text(e.tolerance);
            },
            [&](const DoneEvent& e) {
                return "finished: " + plural(static_cast<std::size_t>(e.vertices), "vertex", "vertices") + ", " +
                       plural(static_cast<std::size_t>(e.faces), face, faces) + ", " +
                       plural(static_cast<std::size_t>(e.merges), "merge", "merges") + ", " +
                       plural(static_cast<std::size_t>(e.inverted_repairs), "repair", "repairs");
            },
            [&](const FacesCreatedEvent& e) {
                return plural(e.faces.size(), face, faces) + " made (" + ids(e.faces) + ")";
            },
            [&](const FacesChangedEvent& e) {
                return plural(e.faces.size(), face, faces) + " given a new " + (flat ? "segment" : "polygon") +
                       " and plane (" + ids(e.faces) + ")";
            },
            [&](const FacesDeletedEvent& e) {
                std::string s = plural(e.faces.size(), face, faces) + " deleted (" + ids(e.faces) + ")";
                if (e.into >= 0)
                    s += ", absorbed by " + std::string(face) + " " + std::to_string(e.into) + ", which takes their coplanar points";
                return s;
            },
            [&](const PointsMovedEvent& e) {
                std::string n = plural(e.points.size(), "point", "points");
                switch (e.status) {
                    case PointStatus::Assigned: return n + " onto conflict lists";
                    case PointStatus::Coplanar: return n + " within tolerance of " + (flat ? "an " : "a ") + std::string(face) + ", above none";
                    case PointStatus::Interior: return n + " inside the hull, never looked at again";
                    case PointStatus::Vertex: return n + (e.points.size() == 1 ? " now a hull vertex" : " now hull vertices");
                    case PointStatus::Unprocessed: return n + " back to unprocessed";
                    case PointStatus::Removed: return n + " removed";
                    case PointStatus::Outside: return n + " left outside: the vertex limit is reached";
                }
                return n + " moved";
            },
            [](const PointsAddedEvent& e) { return plural(e.points.size(), "point", "points") + " added"; },
            [](const PointsRemovedEvent& e) { return plural(e.points.size(), "point", "points") + " removed"; },
            [](const SimplexSearchEvent& e) {
                std::string s = "extreme points " + ids(e.points) + ": the farthest pair " +
                                number_text(e.pair_distance) + " apart";
                if (e.points.size() > 2) s += ", off their line by " + number_text(e.line_distance);
                if (e.points.size() > 3) s += ", off their plane by " + number_text(e.plane_distance);
                return s;
            },
            [&](const ExtremePointEvent& e) {
                return "extreme point: point " + std::to_string(e.point) + ", " + number_text(e.distance) + " above " +
                       face + " " + std::to_string(e.face);
            },
            [&](const VisibleFacesEvent& e) {
                return plural(e.faces.size(), face, faces) + (e.faces.size() == 1 ? " sees" : " see") +
                       " the extreme point";
            },
            [&](const HorizonEvent& e) {
                if (flat) return std::string("horizon: the two vertices where the visible edges end");
                return "horizon of " + plural(e.edges.size(), "edge", "edges") +
                       ", counter-clockwise seen from the extreme point";
            },
            [&](const MergeEvent& e) {
                std::string s = std::string(face) + " " + std::to_string(e.face) + " absorbs " + std::to_string(e.absorbed);
                for (int f : e.also_absorbed) s += " + " + std::to_string(f);
                s += " (" + std::string(enum_name(e.reason));
                if (e.rule != MergeRule::Repair)
                    s += ", " + std::string(enum_name(e.rule)) + " " + number_text(e.distance) + " against " +
                         number_text(e.limit);
                return s + ")";
            },
            [&](const InvertedFaceEvent& e) {
                // Which test caught it: the reference point not behind the plane, or no area.
                const std::string f = std::string(face) + " " + std::to_string(e.face);
                const std::string into = "; it goes into " + std::to_string(e.neighbor);
                if (e.reference_distance >= 0)
                    return f + " inverted: the interior reference point is " + number_text(e.reference_distance) +
                           " above its plane (area " + number_text(e.area) + ")" + into;
                return f + " degenerate: area " + number_text(e.area) + " (the interior reference point is " +
                       number_text(-e.reference_distance) + " behind its plane)" + into;
            },
        },
        event);
}

// ---- EventLog ---------------------------------------------------------------------------------

// Blocks of raw bytes that never move once allocated; a span is kept whole inside one block.
// Not zeroed: every byte handed out is written by the copy at once. Blocks grow from 64 KiB to
// 2 MiB, so that a small run's log costs little and a long run's is faulted in by huge pages
// (big_memory.hpp): page faults were a tenth of a logged build of 10^5 points.
struct EventLog::Arena {
    static constexpr std::size_t kFirstBlock = 64 << 10, kBlock = 2 << 20;
    struct Free {
        void operator()(std::byte* p) const { free_big_block(p); }
    };
    using Block = std::unique_ptr<std::byte[], Free>;
    static Block block(std::size_t bytes) { return Block(static_cast<std::byte*>(allocate_big_block(bytes, 16))); }
    std::vector<Block> blocks;  // the last one is being filled
    std::vector<Block> large;   // spans bigger than the largest block, one each
    std::size_t used = 0, size = 0;  // of the last block

    void* allocate(std::size_t bytes) {
        bytes = (bytes + 15) & ~std::size_t(15);
        if (bytes > kBlock) {
            large.push_back(block(bytes));
            return large.back().get();
        }
        if (used + bytes > size) {
            size = std::min(kBlock, std::max({kFirstBlock, 2 * size, bytes}));
            blocks.push_back(block(size));
            used = 0;
        }
        void* p = blocks.back().get() + used;
        used += bytes;
        return p;
    }
    template <class T> std::span<const T> keep(std::span<const T> data) {
        if (data.empty()) return {};
        T* copy = static_cast<T*>(allocate(data.size_bytes()));
        std::memcpy(static_cast<void*>(copy), data.data(), data.size_bytes());
        return {copy, data.size()};
    }
    std::string_view keep(std::string_view text) {
        const auto kept = keep(std::span<const char>(text.data(), text.size()));
        return {kept.data(), kept.size()};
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

void EventLog::on_event(const Event& event) {
    if ((count_ & (kBlockSize - 1)) == 0) {
        blocks_.emplace_back();
        blocks_.back().reserve(kBlockSize);
    }
    Event& kept = blocks_.back().emplace_back(event);
    ++count_;
    std::visit([&](auto& e) {
        for_each_field(e, [&](std::string_view, auto& value, Ref) {
            using V = std::remove_cvref_t<decltype(value)>;
            if constexpr (is_span_v<V> || std::is_same_v<V, std::string_view>) value = arena_->keep(value);
        });
    }, kept);
}

}  // namespace hullscope
