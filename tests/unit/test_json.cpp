// The JSON the lessons write: slide-order matrices, exact numbers, strict parsing.
#include "json.hpp"

#include <doctest/doctest.h>

#include <stdexcept>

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

TEST_CASE("json: escapes read as JSON defines them, \\u as UTF-8") {
  CHECK(hg::json::parse(R"("a\"b\\c\/d\b\f\n\r\t")").string() == "a\"b\\c/d\b\f\n\r\t");
  CHECK(hg::json::parse(R"("Eltol\u00e1s")").string() == "Eltolás");     // 2 bytes
  CHECK(hg::json::parse(R"("\u2192")").string() == "→");                 // 3 bytes
  CHECK(hg::json::parse(R"("\ud83d\ude00")").string() == "\U0001F600");  // a pair, 4 bytes
  for (const char* bad : {R"("\x")", R"("\u12")", R"("\ud83d")", R"("\ude00")", R"("\u+123")"})
    CHECK_THROWS_AS(hg::json::parse(bad), std::runtime_error);
}

TEST_CASE("json: nesting is limited to 256 levels") {
  CHECK_NOTHROW(hg::json::parse(std::string(256, '[') + std::string(256, ']')));
  CHECK_THROWS_AS(hg::json::parse(std::string(257, '[') + std::string(257, ']')),
                  std::runtime_error);
}
