#include "hullscope/event_json.hpp"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <type_traits>
#include <vector>

#include <nlohmann/json.hpp>

#include "hullscope/event_checks.hpp"
#include "hullscope/event_fields.hpp"
#include "hullscope/numbers.hpp"
#include "hullscope/point_io.hpp"

namespace hullscope {

namespace {

using nlohmann::json;

// ---- writing ----------------------------------------------------------------------------------

json number(double v) { return std::isnan(v) ? json(nullptr) : json(v); }
json vec(Vec3 v) { return json::array({number(v.x), number(v.y), number(v.z)}); }

template <class V> json value_json(const V& value) {
    if constexpr (std::is_same_v<V, int>) {
        return value;
    } else if constexpr (std::is_same_v<V, double>) {
        return number(value);
    } else if constexpr (std::is_enum_v<V>) {
        return std::string(enum_name(value));
    } else if constexpr (std::is_same_v<V, Vec3>) {
        return vec(value);
    } else if constexpr (std::is_same_v<V, std::string_view>) {
        return std::string(value);
    } else if constexpr (std::is_same_v<V, std::span<const Plane>>) {
        json out = json::array();
        for (const Plane& p : value) out.push_back({number(p.normal.x), number(p.normal.y), number(p.normal.z), number(p.offset)});
        return out;
    } else if constexpr (std::is_same_v<V, std::span<const HorizonEdge>>) {
        json out = json::array();
        for (const HorizonEdge& h : value) {
            json edge = json::object();
            for_each_field(h, [&](std::string_view name, const auto& x, Ref) { edge[std::string(name)] = value_json(x); });
            out.push_back(std::move(edge));
        }
        return out;
    } else if constexpr (is_span_v<V>) {
        json out = json::array();
        for (const auto& x : value) out.push_back(value_json(x));
        return out;
    } else {
        static_assert(sizeof(V) == 0, "a field type the JSON writer does not know");
    }
}

// ---- reading ----------------------------------------------------------------------------------

struct Bad {
    std::string what;
};

double read_double(const json& j, const std::string& name) {
    if (j.is_null()) return std::nan("");
    if (j.is_number()) return j.get<double>();
    if (j.is_string()) {
        // A C99 hexadecimal float, for a double written exactly (or a decimal one).
        const std::string s = j.get<std::string>();
        const char* begin = s.c_str();
        char* end = nullptr;
        const double v = std::strtod(begin, &end);
        if (!s.empty() && end == begin + s.size()) return v;
    }
    throw Bad{name + ": " + j.dump() + " is not a number"};
}

int read_int(const json& j, const std::string& name) {
    if (j.is_number_integer()) {
        const auto v = j.get<long long>();
        if (v >= INT32_MIN && v <= INT32_MAX) return static_cast<int>(v);
    }
    throw Bad{name + ": " + j.dump() + " is not a whole number in the 32-bit range"};
}

Vec3 read_vec(const json& j, const std::string& name) {
    if (!j.is_array() || j.size() != 3) throw Bad{name + ": expected [x, y, z], found " + j.dump().substr(0, 60)};
    return {read_double(j[0], name), read_double(j[1], name), read_double(j[2], name)};
}

template <class E> E read_enum(const json& j, const std::string& name) {
    const auto names = enum_names<E>();
    if (j.is_string())
        for (std::size_t i = 0; i < names.size(); ++i)
            if (names[i] == j.get<std::string>()) return static_cast<E>(i);
    std::string all;
    for (std::string_view n : names) all += (all.empty() ? "" : ", ") + std::string(n);
    throw Bad{name + ": " + j.dump() + " is not one of " + all};
}

// The arrays of the event being read, kept from one line to the next for their capacity.
struct Scratch {
    std::vector<std::vector<int>> ints;
    std::vector<std::vector<double>> doubles;
    std::vector<std::vector<Plane>> planes;
    std::vector<std::vector<HorizonEdge>> edges;
    std::vector<std::vector<Vec3>> vecs;
    std::vector<std::string> texts;
    template <class T> std::vector<T>& next(std::vector<std::vector<T>>& pool, std::size_t& used) {
        if (pool.size() <= used) pool.resize(used + 1);
        return pool[used++];
    }
};

const json& array_of(const json& j, const std::string& name) {
    if (!j.is_array()) throw Bad{name + ": expected an array, found " + j.dump().substr(0, 60)};
    return j;
}

template <class V> void read_value(const json& j, const std::string& name, V& value, Scratch& s, std::size_t& used) {
    if constexpr (std::is_same_v<V, int>) {
        value = read_int(j, name);
    } else if constexpr (std::is_same_v<V, double>) {
        value = read_double(j, name);
    } else if constexpr (std::is_enum_v<V>) {
        value = read_enum<V>(j, name);
    } else if constexpr (std::is_same_v<V, Vec3>) {
        value = read_vec(j, name);
    } else if constexpr (std::is_same_v<V, std::string_view>) {
        if (!j.is_string()) throw Bad{name + ": expected a string"};
        if (s.texts.size() <= used) s.texts.resize(used + 1);
        s.texts[used] = j.get<std::string>();
        value = s.texts[used++];
    } else if constexpr (std::is_same_v<V, std::span<const int>>) {
        auto& out = s.next(s.ints, used);
        out.clear();
        for (const json& x : array_of(j, name)) out.push_back(read_int(x, name));
        value = out;
    } else if constexpr (std::is_same_v<V, std::span<const double>>) {
        auto& out = s.next(s.doubles, used);
        out.clear();
        for (const json& x : array_of(j, name)) out.push_back(read_double(x, name));
        value = out;
    } else if constexpr (std::is_same_v<V, std::span<const Vec3>>) {
        auto& out = s.next(s.vecs, used);
        out.clear();
        for (const json& x : array_of(j, name)) out.push_back(read_vec(x, name));
        value = out;
    } else if constexpr (std::is_same_v<V, std::span<const Plane>>) {
        auto& out = s.next(s.planes, used);
        out.clear();
        for (const json& x : array_of(j, name)) {
            if (!x.is_array() || x.size() != 4) throw Bad{name + ": a plane is [nx, ny, nz, offset], not " + x.dump().substr(0, 60)};
            out.push_back({{read_double(x[0], name), read_double(x[1], name), read_double(x[2], name)}, read_double(x[3], name)});
        }
        value = out;
    } else if constexpr (std::is_same_v<V, std::span<const HorizonEdge>>) {
        auto& out = s.next(s.edges, used);
        out.clear();
        for (const json& x : array_of(j, name)) {
            if (!x.is_object()) throw Bad{name + ": an edge is an object {tail, head, inside, outside, outside_distance}"};
            HorizonEdge h;
            std::size_t unused = 0;
            for_each_field(h, [&](std::string_view sub, auto& member, Ref) {
                const auto it = x.find(std::string(sub));
                if (it != x.end()) read_value(*it, name + "." + std::string(sub), member, s, unused);
            });
            out.push_back(h);
        }
        value = out;
    }
}

// One event line.
void read_event(const json& j, Scratch& scratch, StreamChecker& checker, EventLog& log) {
    if (!j.is_object()) throw Bad{"an event is a JSON object"};
    const auto type = j.find("type");
    if (type == j.end() || !type->is_string()) throw Bad{"an event needs its \"type\""};
    const std::string name = type->get<std::string>();
    const int index = event_type_index(name);
    if (index < 0) {
        std::string all;
        for (const EventInfo& info : event_infos()) all += (all.empty() ? "" : ", ") + std::string(info.name);
        throw Bad{"\"" + name + "\" is not an event type (" + all + ")"};
    }
    with_event_type(static_cast<std::size_t>(index), [&](auto e) {
        std::size_t used = 0, known = 1;  // "type"
        for_each_field(e, [&](std::string_view field, auto& value, Ref) {
            const auto it = j.find(std::string(field));
            if (it == j.end()) return;
            ++known;
            read_value(*it, name + ": " + std::string(field), value, scratch, used);
        });
        if (known != j.size())
            for (const auto& [key, unused] : j.items()) {
                bool ok = key == "type";
                for_each_field(e, [&](std::string_view field, const auto&, Ref) { ok = ok || field == key; });
                if (!ok) throw Bad{name + ": no field \"" + key + "\" (a misspelling?)"};
            }
        const Event event = e;
        if (std::string problem = checker.check(event); !problem.empty()) throw Bad{name + ": " + problem};
        log.on_event(event);
    });
}

}  // namespace

json event_to_json(const Event& event, int dimension) {
    json out = json::object();
    out["type"] = std::string(event_type_name(event, dimension));
    std::visit([&](const auto& e) {
        for_each_field(e, [&](std::string_view name, const auto& value, Ref) { out[std::string(name)] = value_json(value); });
    }, event);
    return out;
}

json stream_header_json(std::span<const Vec3> points, int input_dimension, const HullOptions& options) {
    json pts = json::array();
    for (const Vec3& p : points) pts.push_back(vec(p));
    json header = {{"hullscope_stream", kStreamFormatVersion},
                   {"input_dimension", input_dimension},
                   {"tolerance", options.tolerance > 0 ? options.tolerance : 0.0}};
    if (options.max_vertices > 0) header["max_vertices"] = options.max_vertices;
    header["writer"] = "hullscope " + std::string(hullscope_version());
    header["points"] = std::move(pts);
    return header;
}

bool is_event_stream(std::string_view bytes) {
    const std::size_t start = bytes.find_first_not_of(" \t\r\n");
    if (start == std::string_view::npos || bytes[start] != '{') return false;
    const std::string_view first = bytes.substr(start, bytes.find('\n', start) - start);
    return first.find("\"hullscope_stream\"") != std::string_view::npos;
}

Trace parse_event_stream(std::string_view text, const std::string& source, const std::string& folder) {
    Trace t;
    t.from_stream = true;
    Scratch scratch;
    std::optional<StreamChecker> checker;
    int line_number = 0;
    std::size_t pos = 0;
    while (pos < text.size()) {
        std::size_t end = text.find('\n', pos);
        if (end == std::string_view::npos) end = text.size();
        std::string_view line = text.substr(pos, end - pos);
        pos = end + 1;
        ++line_number;
        const std::size_t first = line.find_first_not_of(" \t\r");
        if (first == std::string_view::npos || line[first] == '#') continue;
        try {
            json j = json::parse(line);
            if (!checker) {
                if (!j.is_object() || !j.contains("hullscope_stream"))
                    throw Bad{"the first line is the header, {\"hullscope_stream\": 3, \"points\": [...]}"};
                if (j["hullscope_stream"] != kStreamFormatVersion)
                    throw Bad{"stream format " + j["hullscope_stream"].dump() + " (this hullscope reads 3)"};
                t.input_dimension = j.contains("input_dimension") ? read_int(j["input_dimension"], "input_dimension") : 3;
                if (t.input_dimension != 2 && t.input_dimension != 3) throw Bad{"input_dimension must be 2 or 3"};
                t.options.input_dimension = t.input_dimension;
                t.options.tolerance = j.contains("tolerance") ? read_double(j["tolerance"], "tolerance") : 0;
                if (!std::isfinite(t.options.tolerance) || t.options.tolerance < 0)
                    throw Bad{"tolerance must be a finite number >= 0"};
                t.options.max_vertices = j.contains("max_vertices") ? read_int(j["max_vertices"], "max_vertices") : 0;
                if (t.options.max_vertices != 0 && t.options.max_vertices < 4)
                    throw Bad{"max_vertices must be 0 (no limit) or at least 4"};
                if (j.contains("writer") && !j["writer"].is_string()) throw Bad{"writer must be a string"};
                t.writer_version = j.value("writer", std::string());
                if (j.contains("points")) {
                    for (const json& p : array_of(j["points"], "points")) {
                        const Vec3 v = read_vec(p, "points");
                        if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z))
                            throw Bad{"points: point " + std::to_string(t.points.size()) + " is not finite"};
                        t.points.push_back(v);
                    }
                } else if (j.contains("points_file") && j["points_file"].is_string()) {
                    std::filesystem::path file = j["points_file"].get<std::string>();
                    if (file.is_relative()) file = std::filesystem::path(folder) / file;
                    PointSet set = read_points(file.string());
                    t.points = std::move(set.points);
                } else {
                    throw Bad{"the header needs \"points\" or \"points_file\""};
                }
                checker.emplace(t.points.size());
                continue;
            }
            read_event(j, scratch, *checker, t.log);
        } catch (const json::exception& e) {
            throw ReadError(source + ":" + std::to_string(line_number) + ": not JSON (" + e.what() + ")");
        } catch (const Bad& bad) {
            throw ReadError(source + ":" + std::to_string(line_number) + ": " + bad.what);
        }
    }
    if (!checker) throw ReadError(source + ": the stream is empty (no header line)");
    return t;
}

}  // namespace hullscope
