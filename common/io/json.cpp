// json.cpp: the lessons' JSON: matrices as rows, vectors, quaternions, strict parsing.
#include "io/json.hpp"

#include <algorithm>
#include <cmath>

namespace hg::json {

Value quat(const slide::Quat& q) { return Value::array({q.v.x, q.v.y, q.v.z, q.w}); }

Value quats(const std::vector<slide::Quat>& qs) {
  Value list = Value::array();
  for (const slide::Quat& q : qs) list.push_back(quat(q));
  return list;
}

Value rows(const glm::dmat4& m) {
  Value result = Value::array();
  for (int i = 0; i < 4; ++i) result.push_back({m[0][i], m[1][i], m[2][i], m[3][i]});
  return result;
}

Value rows(const glm::dmat3& m) {
  Value result = Value::array();
  for (int i = 0; i < 3; ++i) result.push_back({m[0][i], m[1][i], m[2][i]});
  return result;
}

Value vec(const glm::dvec3& v) { return Value::array({v.x, v.y, v.z}); }
Value vec(const glm::dvec4& v) { return Value::array({v.x, v.y, v.z, v.w}); }

glm::dmat4 to_mat4(const Value& rows) {
  glm::dmat4 m(0.0);
  if (!rows.is_array() || rows.size() != 4) throw std::runtime_error("a matrix needs 4 rows");
  for (int i = 0; i < 4; ++i) {
    const Value& row = rows.at(size_t(i));
    if (!row.is_array() || row.size() != 4)
      throw std::runtime_error("a matrix row needs 4 entries");
    for (int j = 0; j < 4; ++j) m[j][i] = row.at(size_t(j)).get<double>();
  }
  return m;
}

namespace {

// Only the line breaks and indentation are chosen here; every scalar is nlohmann's text.
// Arrays of numbers stay on one line, so a matrix reads as 4 rows.
void write(std::string& out, const Value& value, int indent, int depth) {
  const std::string pad = "\n" + std::string(size_t(indent * (depth + 1)), ' ');
  const std::string end = "\n" + std::string(size_t(indent * depth), ' ');
  if (value.is_array()) {
    const bool flat =
        std::all_of(value.begin(), value.end(), [](const Value& v) { return v.is_number(); });
    out += '[';
    for (size_t i = 0; i < value.size(); ++i) {
      if (i) out += flat ? ", " : ",";
      if (!flat) out += pad;
      write(out, value[i], indent, depth + 1);
    }
    if (!flat && !value.empty()) out += end;
    out += ']';
  } else if (value.is_object()) {
    out += '{';
    for (auto item = value.begin(); item != value.end(); ++item) {
      if (item != value.begin()) out += ',';
      out += pad + Value(item.key()).dump() + ": ";
      write(out, item.value(), indent, depth + 1);
    }
    if (!value.empty()) out += end;
    out += '}';
  } else {
    if (value.is_number_float() && !std::isfinite(value.get<double>()))
      throw std::domain_error("JSON cannot hold a number that is not finite (NaN or inf)");
    out += value.dump();
  }
}

// nlohmann's parser keeps its own stack, but copying or writing a value recurses once
// per level: a limit keeps a hostile input off the end of the C++ stack.
constexpr int max_depth = 256;

}  // namespace

std::string dump(const Value& value, int indent) {
  std::string out;
  write(out, value, indent, 0);
  return out + "\n";
}

Value parse(std::string_view text) {
  // The callback sees each '[' or '{' with the depth of what holds it (0: the top level).
  const Value::parser_callback_t limit_depth = [](int depth, Value::parse_event_t event,
                                                  Value&) {
    const bool opens = event == Value::parse_event_t::object_start ||
                       event == Value::parse_event_t::array_start;
    if (opens && depth >= max_depth)
      throw ParseError("JSON: nested deeper than " + std::to_string(max_depth) + " levels");
    return true;
  };
  try {
    return Value::parse(text.begin(), text.end(), limit_depth);
  } catch (const Value::parse_error& e) {  // a std::exception only: callers catch this one
    throw ParseError("JSON: malformed at byte " + std::to_string(e.byte) + ": " + e.what());
  } catch (const Value::exception& e) {  // a number too large for a double (out_of_range)
    throw ParseError(std::string("JSON: ") + e.what());
  }
}

}  // namespace hg::json
