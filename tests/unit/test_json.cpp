// The JSON the lessons write: slide-order matrices, exact numbers, strict parsing.
#include "json.hpp"

#include <doctest/doctest.h>

#include <glm/gtc/matrix_transform.hpp>

using namespace hg;

TEST_CASE("json: a matrix is written as rows, m_ij = row i, column j") {
  glm::dmat4 m(1.0);
  m[3][0] = 2.0;  // GLM column 3, row 0: the slide's t_x
  const json::Value rows = json::rows(m);
  CHECK(rows[0][3].number() == 2.0);
  CHECK(rows[3][0].number() == 0.0);
}

TEST_CASE("json: numbers survive the round trip exactly") {
  const glm::dmat4 m = glm::rotate(glm::dmat4(1.0), 0.7, glm::dvec3(1, 2, 3));
  const json::Value back = json::parse(json::dump(json::rows(m)));
  CHECK(json::to_mat4(back) == m);
}

TEST_CASE("json: text is escaped and read back") {
  const json::Value v = json::Object{{"name", "a \"cube\"\n\\ ő"}};
  CHECK(json::parse(json::dump(v))["name"].string() == "a \"cube\"\n\\ ő");
}

TEST_CASE("json: NaN cannot be written") {
  CHECK_THROWS(json::dump(json::Value(std::nan(""))));
}

TEST_CASE("json: malformed input is rejected") {
  CHECK_THROWS(json::parse("{\"a\": 1,}"));
  CHECK_THROWS(json::parse("[1, 2"));
  CHECK_THROWS(json::parse("{} extra"));
  CHECK_THROWS(json::parse("[nan]"));
}
