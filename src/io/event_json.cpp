#include "hullscope/event_json.hpp"

#include <cmath>

#include <nlohmann/json.hpp>

namespace hullscope {

namespace {

using nlohmann::json;


template <class T> json array(std::span<const T> values) {
    json out = json::array();
    for (const T& v : values) out.push_back(v);
    return out;
}

json horizon_json(std::span<const HorizonEdge> edges) {
    json out = json::array();
    for (const HorizonEdge& e : edges)
        out.push_back({{"tail", e.tail},
                       {"head", e.head},
                       {"inside", e.inside},
                       {"outside", e.outside},
                       // null where not recorded (NaN, from a trace of format 1)
                       {"outside_distance", std::isnan(e.outside_distance) ? json(nullptr) : json(e.outside_distance)}});
    return out;
}

// The fields of each event, named as in events.hpp.
json fields(const Event& event) {
    return std::visit(Overloaded{
        [](const DimensionEvent& e) {
            return json{{"dimension", e.dimension},
                        {"input_dimension", e.input_dimension},
                        {"fallback", fallback_name(e.fallback)},
                        {"points", array(e.points)},
                        {"pair_distance", e.pair_distance},
                        {"line_distance", e.line_distance},
                        {"plane_distance", e.plane_distance},
                        {"tolerance", e.tolerance},
                        {"dropped_axis", e.dropped_axis},
                        {"normal", {e.normal.x, e.normal.y, e.normal.z}}};
        },
        [](const InitialSimplexEvent& e) {
            return json{{"points", array(e.points)},
                        {"pair_distance", e.pair_distance},
                        {"line_distance", e.line_distance},
                        {"plane_distance", e.plane_distance},
                        {"faces", array(e.faces)},
                        {"face_vertices", array(e.face_vertices)},
                        {"tolerance", e.tolerance}};
        },
        [](const ExtremePointEvent& e) {
            return json{{"iteration", e.iteration}, {"face", e.face}, {"point", e.point},
                        {"distance", e.distance}};
        },
        [](const VisibleFacesEvent& e) {
            return json{{"iteration", e.iteration}, {"faces", array(e.faces)},
                        {"distances", array(e.distances)}};
        },
        [](const HorizonEvent& e) {
            return json{{"iteration", e.iteration}, {"edges", horizon_json(e.edges)}};
        },
        [](const NewFacesEvent& e) {
            return json{{"iteration", e.iteration},
                        {"apex", e.apex},
                        {"faces", array(e.faces)},
                        {"face_vertices", array(e.face_vertices)},
                        {"deleted_faces", array(e.deleted_faces)},
                        {"removed_vertices", array(e.removed_vertices)}};
        },
        [](const MergeEvent& e) {
            return json{{"iteration", e.iteration},
                        {"face", e.face},
                        {"absorbed", e.absorbed},
                        {"reason", merge_reason_name(e.reason)},
                        {"distance", e.distance},
                        {"tolerance", e.tolerance},
                        {"also_absorbed", array(e.also_absorbed)},
                        {"polygon", array(e.polygon)},
                        {"removed_vertices", array(e.removed_vertices)}};
        },
        [](const InvertedFaceEvent& e) {
            return json{{"iteration", e.iteration},
                        {"face", e.face},
                        {"reference_distance", e.reference_distance},
                        {"area", e.area},
                        {"neighbor", e.neighbor}};
        },
        [](const PointsReassignedEvent& e) {
            return json{{"iteration", e.iteration}, {"points", array(e.points)},
                        {"faces", array(e.faces)}};
        },
        [](const PointsDiscardedEvent& e) {
            return json{{"iteration", e.iteration}, {"points", array(e.points)}};
        },
        [](const PointsCoplanarEvent& e) {
            return json{{"iteration", e.iteration}, {"points", array(e.points)},
                        {"faces", array(e.faces)}};
        },
        [](const DoneEvent& e) {
            return json{{"iterations", e.iterations},
                        {"vertices", e.vertices},
                        {"faces", e.faces},
                        {"edges", e.edges},
                        {"merges", e.merges},
                        {"inverted_repairs", e.inverted_repairs},
                        {"tolerance", e.tolerance}};
        },
    }, event);
}

}  // namespace

nlohmann::json event_to_json(const Event& event) {
    json out = fields(event);
    out["type"] = event_type_name(event);
    return out;
}

}  // namespace hullscope
