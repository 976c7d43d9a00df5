// A small JSON value: lessons build it for --json, tests parse it back.
#pragma once

#include <glm/glm.hpp>

#include <map>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

namespace hg::json {

struct Value;
using Array = std::vector<Value>;
using Object = std::vector<std::pair<std::string, Value>>;  // keeps the written order

struct Value {
  std::variant<std::nullptr_t, bool, double, std::string, Array, Object> data;

  Value() : data(nullptr) {}
  Value(bool b) : data(b) {}
  Value(double d) : data(d) {}
  Value(int i) : data(double(i)) {}
  Value(const char* s) : data(std::string(s)) {}
  Value(std::string s) : data(std::move(s)) {}
  Value(Array a) : data(std::move(a)) {}
  Value(Object o) : data(std::move(o)) {}

  // Lookups for readers (tests); std::out_of_range / std::bad_variant_access on misuse.
  const Value& operator[](std::string_view key) const;
  const Value& operator[](size_t index) const;
  double number() const { return std::get<double>(data); }
  const std::string& string() const { return std::get<std::string>(data); }
  const Array& array() const { return std::get<Array>(data); }
  const Object& object() const { return std::get<Object>(data); }
  bool contains(std::string_view key) const;
};

// Matrices as the slides write them: a list of 4 rows, m_ij = row i, column j.
Value rows(const glm::dmat4& m);
Value vec(const glm::dvec3& v);
Value vec(const glm::dvec4& v);
glm::dmat4 to_mat4(const Value& rows);  // the inverse of rows(), for readers

// Shortest text that reads back to the same double; NaN/inf are errors (not JSON).
std::string dump(const Value& value, int indent = 2);

// Strict parser; throws std::runtime_error with the byte offset on malformed input.
Value parse(std::string_view text);

}  // namespace hg::json
