// The JSON the lessons write: slide-order matrices, exact numbers, strict parsing.
#include "io/json.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include <glm/gtc/matrix_transform.hpp>

using namespace hg;

TEST_CASE("json: a matrix is written as rows, m_ij = row i, column j") {
  glm::dmat4 m(1.0);
  m[3][0] = 2.0;  // GLM column 3, row 0: the slide's t_x
  const json::Value rows = json::rows(m);
  CHECK(rows.at(0).at(3).get<double>() == 2.0);
  CHECK(rows.at(3).at(0).get<double>() == 0.0);
}

TEST_CASE("json: a matrix is laid out as 4 lines, one per row") {
  glm::dmat4 m(1.0);
  m[3][0] = 2.5;  // the slide's t_x
  CHECK(json::dump(json::Value::object({{"T", json::rows(m)}})) ==
        "{\n"
        "  \"T\": [\n"
        "    [1.0, 0.0, 0.0, 2.5],\n"
        "    [0.0, 1.0, 0.0, 0.0],\n"
        "    [0.0, 0.0, 1.0, 0.0],\n"
        "    [0.0, 0.0, 0.0, 1.0]\n"
        "  ]\n"
        "}\n");
}

TEST_CASE("json: numbers survive the round trip exactly") {
  const glm::dmat4 m = glm::rotate(glm::dmat4(1.0), 0.7, glm::dvec3(1, 2, 3));
  const json::Value back = json::parse(json::dump(json::rows(m)));
  CHECK(json::to_mat4(back) == m);
  // The extremes of a double: the smallest subnormal and the largest finite value.
  for (const double d : {std::numeric_limits<double>::denorm_min(),
                         std::numeric_limits<double>::max(), 0.1, -1.0 / 3.0})
    CHECK(json::parse(json::dump(json::Value(d))).get<double>() == d);
}

TEST_CASE("json: text is escaped and read back") {
  const json::Value v = json::Value::object({{"name", "a \"cube\"\n\\ ő"}});
  CHECK(json::dump(v) == "{\n  \"name\": \"a \\\"cube\\\"\\n\\\\ ő\"\n}\n");  // UTF-8 as is
  CHECK(json::parse(json::dump(v)).at("name").get<std::string>() == "a \"cube\"\n\\ ő");
}

TEST_CASE("json: a number that is not finite cannot be written, nested or not") {
  CHECK_THROWS_AS(json::dump(json::Value(std::nan(""))), std::domain_error);
  const json::Value deep = json::Value::object(
      {{"rows", json::Value::array({json::vec(glm::dvec3(1, HUGE_VAL, 0))})}});
  CHECK_THROWS_AS(json::dump(deep), std::domain_error);
}

TEST_CASE("json: malformed input is rejected with the byte where it went wrong") {
  CHECK_THROWS_AS(json::parse("{\"a\": 1,}"), std::runtime_error);
  CHECK_THROWS_AS(json::parse("[1, 2"), std::runtime_error);
  CHECK_THROWS_AS(json::parse("{} extra"), std::runtime_error);
  CHECK_THROWS_AS(json::parse("[nan]"), std::runtime_error);
  CHECK_THROWS_AS(json::parse("[1e999]"), std::runtime_error);  // beyond a double
  CHECK_THROWS_AS(json::parse("[1] // comment"), std::runtime_error);
  CHECK_THROWS_WITH(json::parse("[1, 2,]"), doctest::Contains("at byte 7"));  // the ']'
}

TEST_CASE("json: escapes read as JSON defines them, \\u as UTF-8") {
  CHECK(json::parse(R"("a\"b\\c\/d\b\f\n\r\t")").get<std::string>() == "a\"b\\c/d\b\f\n\r\t");
  CHECK(json::parse(R"("Eltol\u00e1s")").get<std::string>() == "Eltolás");     // 2 bytes
  CHECK(json::parse(R"("\u2192")").get<std::string>() == "→");                 // 3 bytes
  CHECK(json::parse(R"("\ud83d\ude00")").get<std::string>() == "\U0001F600");  // a pair
  for (const char* bad : {R"("\x")", R"("\u12")", R"("\ud83d")", R"("\ude00")", R"("\u+123")"})
    CHECK_THROWS_AS(json::parse(bad), std::runtime_error);
}

TEST_CASE("json: a control character is written as a \\u escape") {
  CHECK(json::dump(json::Value(std::string("a\x01"))) == "\"a\\u0001\"\n");
}

TEST_CASE("json: nesting is limited to 256 levels") {
  CHECK_NOTHROW(json::parse(std::string(256, '[') + std::string(256, ']')));
  CHECK_THROWS_AS(json::parse(std::string(257, '[') + std::string(257, ']')),
                  std::runtime_error);
}
