// The JSON Schema of the event stream (src/io/event_stream.schema.json) against the events' field
// tables (events.hpp): one definition an event type, its "type" the type's names, its properties
// exactly the table's fields, each of the kind the field's C++ type is written as, the
// enumerations' names those of enum_names; nothing else in the stream's oneOf. So the schema a
// writer validates against cannot drift from what hullscope reads.
#include <fstream>
#include <set>
#include <string>
#include <type_traits>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "hullscope/event_fields.hpp"
#include "hullscope/events.hpp"

namespace hullscope {
namespace {

using nlohmann::json;

json load_schema() {
    std::ifstream in(HULLSCOPE_EVENT_SCHEMA);
    EXPECT_TRUE(in) << "cannot open " << HULLSCOPE_EVENT_SCHEMA;
    return json::parse(in);
}

const json& schema() {
    static const json s = load_schema();
    return s;
}

// "#/$defs/NAME" -> NAME; "" for anything else.
std::string def_name(const json& ref) {
    static const std::string prefix = "#/$defs/";
    if (!ref.is_object() || !ref.contains("$ref") || !ref["$ref"].is_string()) return "";
    const std::string r = ref["$ref"].get<std::string>();
    return r.rfind(prefix, 0) == 0 ? r.substr(prefix.size()) : "";
}

template <class E> std::string enum_def();
template <> std::string enum_def<StageKind>() { return "stage_kind"; }
template <> std::string enum_def<Fallback>() { return "fallback"; }
template <> std::string enum_def<PointStatus>() { return "point_status"; }
template <> std::string enum_def<MergeReason>() { return "merge_reason"; }
template <> std::string enum_def<MergeRule>() { return "merge_rule"; }

// The definition a field of C++ type V must refer to, as event_json.cpp writes and reads it.
template <class V> std::string def_for() {
    if constexpr (std::is_same_v<V, int>) return "integer";
    else if constexpr (std::is_same_v<V, double>) return "number";
    else if constexpr (std::is_same_v<V, std::string_view>) return "text";
    else if constexpr (std::is_same_v<V, Vec3>) return "vec3";
    else if constexpr (std::is_enum_v<V>) return enum_def<V>();
    else if constexpr (std::is_same_v<V, std::span<const int>>) return "integers";
    else if constexpr (std::is_same_v<V, std::span<const double>>) return "numbers";
    else if constexpr (std::is_same_v<V, std::span<const Vec3>>) return "vec3s";
    else if constexpr (std::is_same_v<V, std::span<const Plane>>) return "planes";
    else if constexpr (std::is_same_v<V, std::span<const HorizonEdge>>) return "horizon_edges";
    else static_assert(sizeof(V) == 0, "a field type the schema test does not know");
}

// The names of an enumeration in the schema equal enum_names<E>(), in order.
template <class E> void expect_enum_names() {
    const json& def = schema()["$defs"][enum_def<E>()];
    json want = json::array();
    for (std::string_view n : enum_names<E>()) want.push_back(std::string(n));
    EXPECT_EQ(def["enum"], want) << enum_def<E>();
}

// Every property of `object_def` matches a field of T's table (name and kind), and the other way
// round; objects refuse other properties.
template <class T> void expect_fields(const json& object_def, const std::string& what, std::set<std::string> extra) {
    ASSERT_TRUE(object_def.is_object()) << what << ": no definition";
    EXPECT_EQ(object_def.value("type", ""), "object") << what;
    EXPECT_EQ(object_def.value("additionalProperties", true), false) << what;
    const json& props = object_def["properties"];
    std::set<std::string> table = extra;
    T value{};
    for_each_field(value, [&]<class V>(std::string_view name, const V&, Ref) {
        const std::string key(name);
        table.insert(key);
        ASSERT_TRUE(props.contains(key)) << what << ": the schema lacks the field \"" << key << "\"";
        EXPECT_EQ(def_name(props[key]), def_for<V>()) << what << "." << key;
        EXPECT_TRUE(schema()["$defs"].contains(def_for<V>())) << what << "." << key << ": no $defs/" << def_for<V>();
    });
    std::set<std::string> in_schema;
    for (const auto& [key, unused] : props.items()) in_schema.insert(key);
    EXPECT_EQ(in_schema, table) << what << ": the schema's fields differ from the field table";
}

TEST(EventSchema, IsADraft2020_12SchemaOfOneLine) {
    EXPECT_EQ(schema().value("$schema", ""), "https://json-schema.org/draft/2020-12/schema");
    ASSERT_TRUE(schema()["oneOf"].is_array());
    EXPECT_EQ(def_name(schema()["oneOf"][0]), "header");
}

TEST(EventSchema, HasEveryEventTypeAndNoOther) {
    std::set<std::string> listed;
    for (const json& alt : schema()["oneOf"]) {
        const std::string name = def_name(alt);
        EXPECT_FALSE(name.empty()) << "oneOf holds " << alt.dump();
        if (name != "header") listed.insert(name);
    }
    std::set<std::string> types;
    for (const EventInfo& info : event_infos()) types.insert(std::string(info.name));
    EXPECT_EQ(listed, types);
}

TEST(EventSchema, EachTypeIsNamedInBothDimensionsWords) {
    for (const EventInfo& info : event_infos()) {
        const json& def = schema()["$defs"][std::string(info.name)];
        std::set<std::string> want = {std::string(info.name), std::string(info.name_2d)};
        std::set<std::string> names;
        for (const json& n : def["properties"]["type"]["enum"]) names.insert(n.get<std::string>());
        EXPECT_EQ(names, want) << info.name;
        EXPECT_EQ(def["required"], json::array({"type"})) << info.name;
    }
}

TEST(EventSchema, EachTypeHasExactlyItsTablesFields) {
    for (std::size_t i = 0; i < kEventTypeCount; ++i)
        with_event_type(i, [&](auto e) {
            using T = decltype(e);
            const std::string name(T::info.name);
            expect_fields<T>(schema()["$defs"][name], name, {"type"});
        });
}

TEST(EventSchema, HorizonEdgesHaveTheirTablesFields) {
    expect_fields<HorizonEdge>(schema()["$defs"]["horizon_edge"], "horizon_edge", {});
}

TEST(EventSchema, EnumerationsHaveTheReadersNames) {
    expect_enum_names<StageKind>();
    expect_enum_names<Fallback>();
    expect_enum_names<PointStatus>();
    expect_enum_names<MergeReason>();
    expect_enum_names<MergeRule>();
}

}  // namespace
}  // namespace hullscope
