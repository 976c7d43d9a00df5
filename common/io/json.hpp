// The JSON the lessons write (--json) and the tests read back. nlohmann/json holds,
// writes and parses the values; this layer adds what the slides need: matrices as rows,
// a layout that keeps a matrix on 4 lines, and errors as std::runtime_error.
#pragma once

#include "math/slides.hpp"

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include <stdexcept>
#include <string>
#include <string_view>

namespace hg::json {

// ordered_json: an object keeps its keys in the order they were written, as the lesson
// contract lists them. Readers use .at("key"): const operator[] of a missing key is UB.
using Value = nlohmann::ordered_json;

// What parse() throws: the byte offset of the fault is in the message.
struct ParseError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Matrices as the slides write them: a list of 4 rows, m_ij = row i, column j.
Value rows(const glm::dmat4& m);
Value rows(const glm::dmat3& m);                  // 3 rows of 3
Value quat(const slide::Quat& q);                 // [x, y, z, w], the vector part first
Value quats(const std::vector<slide::Quat>& qs);  // a list of them: keys, control points
Value vec(const glm::dvec3& v);
Value vec(const glm::dvec4& v);
glm::dmat4 to_mat4(const Value& rows);  // the inverse of rows(), for readers

// nlohmann's text for every scalar (escaped strings, shortest round-trip numbers), laid
// out so an array of numbers stays on one line; ends with a newline. NaN and infinity
// are not JSON: std::domain_error (nlohmann alone would write null).
std::string dump(const Value& value, int indent = 2);

// Strict JSON (no comments, no trailing commas or text), nested at most 256 levels deep;
// throws ParseError on anything else.
Value parse(std::string_view text);

}  // namespace hg::json
