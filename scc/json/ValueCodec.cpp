#include "scc/json/ValueCodec.h"

#include <charconv>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>

namespace scc::json {
namespace {

using model::TypeKind;
using model::Value;
using nlohmann::json;

constexpr std::string_view kSingle = "::armarx::SingleVariantBase";
constexpr std::string_view kList = "::armarx::SingleTypeVariantListBase";
constexpr std::string_view kMap = "::armarx::StringValueMapBase";

struct Fail {
  std::string message;
};

std::string describe(const json& j) {
  switch (j.type()) {
    case json::value_t::null:
      return "null";
    case json::value_t::boolean:
      return "a boolean";
    case json::value_t::string:
      return "a string";
    case json::value_t::number_integer:
    case json::value_t::number_unsigned:
      return "an integer";
    case json::value_t::number_float:
      return "a number";
    case json::value_t::object:
      return "an object";
    case json::value_t::array:
      return "an array";
    default:
      return "a value";
  }
}

const json& member(const json& obj, const char* key, std::string_view where) {
  if (!obj.is_object())
    throw Fail{std::string(where) + " must be an object, found " + describe(obj)};
  auto it = obj.find(key);
  if (it == obj.end()) throw Fail{std::string(where) + " has no \"" + key + "\""};
  return *it;
}

float toFloat(const json& j, std::string_view what) {
  if (!j.is_number()) throw Fail{std::string(what) + " must be a number, found " + describe(j)};
  double d = j.get<double>();
  // Beyond half a step above the largest float a conversion would not round but overflow
  // (undefined behaviour); up to there it rounds to the largest float.
  constexpr double kLimit = static_cast<double>(std::numeric_limits<float>::max()) + 0x1p103;
  if (std::fabs(d) >= kLimit)
    throw Fail{std::string(what) + " " + j.dump() + " does not fit in a float"};
  return static_cast<float>(d);
}

// An integer of at most 32 bits, from any JSON number that holds one exactly. Unsigned and
// large numbers are checked before any conversion, so that none wraps around.
std::int32_t toInt32(const json& v, std::string_view what) {
  constexpr auto kMin = std::numeric_limits<std::int32_t>::min();
  constexpr auto kMax = std::numeric_limits<std::int32_t>::max();
  bool fits = false;
  if (v.is_number_unsigned()) {
    fits = v.get<std::uint64_t>() <= static_cast<std::uint64_t>(kMax);
  } else if (v.is_number_integer()) {
    fits = v.get<std::int64_t>() >= kMin && v.get<std::int64_t>() <= kMax;
  } else if (v.is_number_float()) {
    double d = v.get<double>();
    if (std::trunc(d) != d) throw Fail{"expected " + std::string(what) + ", found a number"};
    fits = d >= kMin && d <= kMax;
  } else {
    throw Fail{"expected " + std::string(what) + ", found " + describe(v)};
  }
  if (!fits) throw Fail{"integer " + v.dump() + " does not fit in an int"};
  return v.is_number_float() ? static_cast<std::int32_t>(v.get<double>())
                             : static_cast<std::int32_t>(v.get<std::int64_t>());
}

std::string toString(const json& j, std::string_view what) {
  if (!j.is_string()) throw Fail{std::string(what) + " must be a string, found " + describe(j)};
  return j.get<std::string>();
}

model::Vector3 vec3(const json& v, std::string_view where) {
  return {toFloat(member(v, "x", where), "x"), toFloat(member(v, "y", where), "y"),
          toFloat(member(v, "z", where), "z")};
}
model::Quaternion quat(const json& v, std::string_view where) {
  return {toFloat(member(v, "qw", where), "qw"), toFloat(member(v, "qx", where), "qx"),
          toFloat(member(v, "qy", where), "qy"), toFloat(member(v, "qz", where), "qz")};
}
model::Frame frame(const json& v, std::string_view where) {
  model::Frame f;
  f.frame = toString(member(v, "frame", where), "frame");
  if (v.contains("agent")) f.agent = toString(v["agent"], "agent");
  return f;
}

// The value part of a single variant, for a single kind.
Value decodeSingle(const json& v, TypeKind kind) {
  const std::string_view where = "the value";
  switch (kind) {
    case TypeKind::Bool:
      if (!v.is_boolean()) throw Fail{"expected true or false, found " + describe(v)};
      return v.get<bool>();
    case TypeKind::Int:
      return toInt32(v, "an integer");
    case TypeKind::Float:
      return toFloat(v, where);
    case TypeKind::Double:
      if (!v.is_number()) throw Fail{"expected a number, found " + describe(v)};
      return v.get<double>();
    case TypeKind::String:
      return toString(v, where);
    case TypeKind::Vector3:
      return vec3(v, where);
    case TypeKind::Quaternion:
      return quat(v, where);
    case TypeKind::Pose:
      return model::Pose{vec3(v, where), quat(v, where)};
    case TypeKind::FramedPosition:
      return model::FramedPosition{vec3(v, where), frame(v, where)};
    case TypeKind::FramedDirection:
      return model::FramedDirection{vec3(v, where), frame(v, where)};
    case TypeKind::FramedOrientation:
      return model::FramedOrientation{quat(v, where), frame(v, where)};
    case TypeKind::FramedPose:
      return model::FramedPose{{vec3(v, where), quat(v, where)}, frame(v, where)};
    case TypeKind::Matrix: {
      model::Matrix m;
      const json& rows = member(v, "rows", where);
      const json& cols = member(v, "cols", where);
      if (!rows.is_number_integer() || !cols.is_number_integer())
        throw Fail{"rows and cols must be integers"};
      m.rows = toInt32(rows, "an integer for rows");
      m.cols = toInt32(cols, "an integer for cols");
      if (m.rows < 0 || m.cols < 0 || m.rows > 4096 || m.cols > 4096)
        throw Fail{"matrix size out of range"};
      const json& data = member(v, "data", where);
      if (!data.is_array()) throw Fail{"data must be an array"};
      if (data.size() != static_cast<std::size_t>(m.rows) * static_cast<std::size_t>(m.cols)) {
        throw Fail{"data has " + std::to_string(data.size()) + " numbers, rows*cols is " +
                   std::to_string(m.rows * m.cols)};
      }
      for (const json& d : data)
        m.data.push_back(toFloat(d, "a matrix entry"));
      return m;
    }
    case TypeKind::ChannelRef:
      return model::ChannelRef{toString(member(v, "observerName", where), "observerName"),
                               toString(member(v, "channelName", where), "channelName")};
    case TypeKind::DatafieldRef:
      return model::DatafieldRef{toString(member(v, "observerName", where), "observerName"),
                                 toString(member(v, "channelName", where), "channelName"),
                                 toString(member(v, "datafieldName", where), "datafieldName")};
    default:
      break;
  }
  throw Fail{"unsupported type"};
}

Value decodeArmarXSingle(const json& j, TypeKind kind) {
  const json& type = member(j, "type", "the value");
  if (!type.is_string() || type.get<std::string>() != kSingle) {
    throw Fail{"expected \"type\":\"" + std::string(kSingle) + "\" for a " +
               std::string(model::docNameOf(kind)) + " value"};
  }
  const json& variant = member(j, "variant", "the value");
  std::string typeName = toString(member(variant, "typeName", "\"variant\""), "typeName");
  auto found = model::singleKindOf(typeName);
  if (!found) throw Fail{"unknown typeName '" + typeName + "'"};
  if (*found != kind) {
    throw Fail{"typeName '" + typeName + "' does not match the parameter type '" +
               std::string(model::iceIdOf(kind)) + "'"};
  }
  return decodeSingle(member(variant, "value", "\"variant\""), kind);
}

Value decodeArmarX(const json& j, const model::Type& type) {
  if (type.kind == TypeKind::List) {
    const json& t = member(j, "type", "the list");
    if (!t.is_string() || t.get<std::string>() != kList) {
      throw Fail{"a list value needs \"type\":\"" + std::string(kList) + "\""};
    }
    const json& array = member(j, "array", "the list");
    if (!array.is_array()) throw Fail{"\"array\" must be an array, found " + describe(array)};
    model::ValueList list{type.element, {}};
    for (std::size_t i = 0; i < array.size(); ++i) {
      try {
        list.items.push_back(decodeArmarXSingle(array[i], type.element));
      } catch (const Fail& f) {
        throw Fail{"element " + std::to_string(i) + ": " + f.message};
      }
    }
    return list;
  }
  if (type.kind == TypeKind::Map) {
    const json& t = member(j, "type", "the map");
    if (!t.is_string() || t.get<std::string>() != kMap) {
      throw Fail{"a map value needs \"type\":\"" + std::string(kMap) + "\""};
    }
    const json& map = member(j, "map", "the map");
    if (!map.is_object()) throw Fail{"\"map\" must be an object, found " + describe(map)};
    model::ValueMap out{type.element, {}};
    for (const auto& [key, item] : map.items()) {
      try {
        out.items.emplace(key, decodeArmarXSingle(item, type.element));
      } catch (const Fail& f) {
        throw Fail{"key '" + key + "': " + f.message};
      }
    }
    return out;
  }
  return decodeArmarXSingle(j, type.kind);
}

Value decodePlain(const json& j, const model::Type& type) {
  if (type.kind == TypeKind::List) {
    if (!j.is_array())
      throw Fail{"expected a JSON array for " + type.docName() + ", found " + describe(j)};
    model::ValueList list{type.element, {}};
    for (std::size_t i = 0; i < j.size(); ++i) {
      try {
        list.items.push_back(decodeSingle(j[i], type.element));
      } catch (const Fail& f) {
        throw Fail{"element " + std::to_string(i) + ": " + f.message};
      }
    }
    return list;
  }
  if (type.kind == TypeKind::Map) {
    if (!j.is_object())
      throw Fail{"expected a JSON object for " + type.docName() + ", found " + describe(j)};
    model::ValueMap map{type.element, {}};
    for (const auto& [key, item] : j.items()) {
      try {
        map.items.emplace(key, decodeSingle(item, type.element));
      } catch (const Fail& f) {
        throw Fail{"key '" + key + "': " + f.message};
      }
    }
    return map;
  }
  return decodeSingle(j, type.kind);
}

Expected<json> parseJson(std::string_view text) {
  try {
    return json::parse(text);
  } catch (const json::parse_error& e) {
    std::string what = e.what();
    // "[json.exception.parse_error.101] parse error at line 1, column 5: syntax error ..."
    std::size_t colon = what.find(": ");
    std::size_t offset = e.byte > 0 ? e.byte - 1 : 0;
    return Error{"invalid JSON: " + (colon != std::string::npos ? what.substr(colon + 2) : what),
                 offset};
  } catch (const json::out_of_range& e) {
    // A number beyond a double ("1e400") is no parse_error for nlohmann-json but out_of_range
    // 406: "[json.exception.out_of_range.406] number overflow parsing '1e400'".
    std::string what = e.what();
    std::size_t open = what.find('\'');
    std::size_t close = what.rfind('\'');
    std::string number =
        open != std::string::npos && close > open ? what.substr(open + 1, close - open - 1) : "";
    std::size_t offset = number.empty() ? std::string_view::npos : text.find(number);
    return Error{"invalid JSON: the number " + number + " is out of range (beyond a double)",
                 offset != std::string_view::npos ? offset : 0};
  }
}

template <typename Decode>
Expected<Value> decodeWith(std::string_view text, const model::Type& type, Decode decode) {
  if (!type.valid()) return Error{"unknown type"};
  auto parsed = parseJson(text);
  if (!parsed) return parsed.error();
  try {
    return decode(*parsed, type);
  } catch (const Fail& f) {
    return Error{f.message};
  } catch (const json::exception& e) {
    return Error{e.what()};
  }
}

// A float written with the fewest digits that read back as the same float.
double shortestDouble(float f) {
  char buf[32];
  auto [end, ec] = std::to_chars(buf, buf + sizeof buf, f);
  if (ec != std::errc()) return f;
  double d = 0;
  std::from_chars(buf, end, d);
  return d;
}

json plainSingle(const Value& v);

json vecJson(const model::Vector3& p) {
  return {{"x", shortestDouble(p.x)}, {"y", shortestDouble(p.y)}, {"z", shortestDouble(p.z)}};
}
void addQuat(json& j, const model::Quaternion& q) {
  j["qw"] = shortestDouble(q.qw);
  j["qx"] = shortestDouble(q.qx);
  j["qy"] = shortestDouble(q.qy);
  j["qz"] = shortestDouble(q.qz);
}
void addFrame(json& j, const model::Frame& f) {
  j["frame"] = f.frame;
  j["agent"] = f.agent;
}

json plainSingle(const Value& v) {
  switch (v.kind()) {
    case TypeKind::Bool:
      return *v.get<bool>();
    case TypeKind::Int:
      return *v.get<std::int32_t>();
    case TypeKind::Float:
      return shortestDouble(*v.get<float>());
    case TypeKind::Double:
      return *v.get<double>();
    case TypeKind::String:
      return *v.get<std::string>();
    case TypeKind::Vector3:
      return vecJson(*v.get<model::Vector3>());
    case TypeKind::Quaternion: {
      json j = json::object();
      addQuat(j, *v.get<model::Quaternion>());
      return j;
    }
    case TypeKind::Pose: {
      const auto& p = *v.get<model::Pose>();
      json j = vecJson(p.position);
      addQuat(j, p.orientation);
      return j;
    }
    case TypeKind::FramedPosition: {
      const auto& p = *v.get<model::FramedPosition>();
      json j = vecJson(p.position);
      addFrame(j, p.frame);
      return j;
    }
    case TypeKind::FramedDirection: {
      const auto& p = *v.get<model::FramedDirection>();
      json j = vecJson(p.direction);
      addFrame(j, p.frame);
      return j;
    }
    case TypeKind::FramedOrientation: {
      const auto& p = *v.get<model::FramedOrientation>();
      json j = json::object();
      addQuat(j, p.orientation);
      addFrame(j, p.frame);
      return j;
    }
    case TypeKind::FramedPose: {
      const auto& p = *v.get<model::FramedPose>();
      json j = vecJson(p.pose.position);
      addQuat(j, p.pose.orientation);
      addFrame(j, p.frame);
      return j;
    }
    case TypeKind::Matrix: {
      const auto& m = *v.get<model::Matrix>();
      json data = json::array();
      for (float f : m.data)
        data.push_back(shortestDouble(f));
      return {{"rows", m.rows}, {"cols", m.cols}, {"data", data}};
    }
    case TypeKind::ChannelRef: {
      const auto& c = *v.get<model::ChannelRef>();
      return {{"observerName", c.observer}, {"channelName", c.channel}};
    }
    case TypeKind::DatafieldRef: {
      const auto& d = *v.get<model::DatafieldRef>();
      return {
          {"observerName", d.observer}, {"channelName", d.channel}, {"datafieldName", d.datafield}};
    }
    default:
      return nullptr;
  }
}

json armarxSingle(const Value& v) {
  json variant;
  variant["typeName"] = std::string(model::iceIdOf(v.kind()));
  variant["value"] = plainSingle(v);
  json j;
  j["type"] = std::string(kSingle);
  j["variant"] = std::move(variant);
  return j;
}

}  // namespace

Expected<Value> parseArmarXValue(std::string_view json, const model::Type& type) {
  return decodeWith(json, type, decodeArmarX);
}

Expected<Value> parseAnyValue(std::string_view text, const model::Type& type) {
  return decodeWith(text, type, [](const nlohmann::json& j, const model::Type& t) {
    bool armarx = j.is_object() && j.contains("type") && j["type"].is_string() &&
                  j["type"].get<std::string>().rfind("::armarx::", 0) == 0;
    return armarx ? decodeArmarX(j, t) : decodePlain(j, t);
  });
}

std::string encodeArmarXValue(const Value& value) {
  if (const auto* list = value.get<model::ValueList>()) {
    json array = json::array();
    for (const Value& item : list->items)
      array.push_back(armarxSingle(item));
    return json{{"array", array}, {"type", std::string(kList)}}.dump();
  }
  if (const auto* map = value.get<model::ValueMap>()) {
    json items = json::object();
    for (const auto& [k, item] : map->items)
      items[k] = armarxSingle(item);
    return json{{"map", items}, {"type", std::string(kMap)}}.dump();
  }
  return armarxSingle(value).dump();
}

std::string encodePlainValue(const Value& value) {
  if (const auto* list = value.get<model::ValueList>()) {
    json array = json::array();
    for (const Value& item : list->items)
      array.push_back(plainSingle(item));
    return array.dump();
  }
  if (const auto* map = value.get<model::ValueMap>()) {
    json items = json::object();
    for (const auto& [k, item] : map->items)
      items[k] = plainSingle(item);
    return items.dump();
  }
  return plainSingle(value).dump();
}

}  // namespace scc::json
