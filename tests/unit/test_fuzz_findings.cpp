// What the fuzzers of tests/fuzz found, one case per finding, with the input they found
// (reduced by hand).
#include "base/error.hpp"  // hg::UsageError
#include "io/json.hpp"     // hg::json::parse
#include "lesson/cli.hpp"  // hg::parse_number, hg::CommandLine: the command line

#include <doctest/doctest.h>

#include <stdexcept>
#include <string>

namespace {

bool one_line(const std::string& text) { return text.find('\n') == std::string::npos; }

}  // namespace

// fuzz_cli: docs/LESSON_CONTRACT.md promises a one-line error, but the error quotes the
// value verbatim, newline and all (cli.cpp, in_quotes). Found as the argv
// "-s\n0,1,0,120/0.07,0.0.34,1\x03\0\0\00.4\n" (a NUL splits the arguments).
TEST_CASE("fuzz finding: a value with a newline still gives a one-line error") {
  try {
    hg::parse_number("0.4\n1", "--s", {-1, 1});
    FAIL("no error");
  } catch (const hg::UsageError& e) {
    CHECK(one_line(e.what()));
  }
}

// fuzz_cli: the hint for a file name that starts with "-" repeated the name verbatim,
// newline and all. Found as the argv "--json\0--\377…\377-t\n0=\nm".
TEST_CASE("fuzz finding: a file name like an option, with a newline, gives a one-line error") {
  hg::CommandLine cli("00_test", "test");
  const char* argv[] = {"00_test", "--json", "--x\ny"};
  try {
    cli.parse(3, argv);
    FAIL("no error");
  } catch (const hg::UsageError& e) {
    CHECK(one_line(e.what()));
    CHECK(std::string(e.what()).find("\"./--x\\ny\"") != std::string::npos);
  }
}

TEST_CASE("fuzz finding: a lesson option's value with a newline gives a one-line error") {
  double s = 0;
  hg::CommandLine cli("00_test", "test");
  cli.option("--s", "S", "shear factor", s, {-1, 1});
  const char* argv[] = {"00_test", "--s", "0.4\n1"};
  try {
    cli.parse(3, argv);
    FAIL("no error");
  } catch (const hg::UsageError& e) {
    CHECK(one_line(e.what()));
  }
}

// fuzz_json: a \u escape that is not four hex digits reached std::stoi in the parser
// written here before nlohmann/json, whose std::invalid_argument is not the
// std::runtime_error parse promises; nlohmann's own error must be wrapped the same way.
// Found as {"ubc\"\ul": "\u0000"}.
TEST_CASE("fuzz finding: a bad \\u escape is a JSON error, not std::invalid_argument") {
  CHECK_THROWS_AS(hg::json::parse(R"({"ubc\"\ul": "\u0000"})"), std::runtime_error);
  CHECK_THROWS_AS(hg::json::parse(R"(["\uzzzz"])"), std::runtime_error);
}

// fuzz_json: the parser written here before nlohmann/json recursed once per nesting
// level, so a deep enough input overflowed the stack (AddressSanitizer: stack-overflow).
// Found with 200000 '[' as the input; the bounded fuzz run keeps inputs under 4096 bytes
// and cannot reach it. nlohmann parses without recursion, but copying or writing a value
// recurses: the depth limit still refuses it, closed or not.
TEST_CASE("fuzz finding: deep nesting is a JSON error, not a stack overflow") {
  CHECK_THROWS_AS(hg::json::parse(std::string(200000, '[')), std::runtime_error);
  CHECK_THROWS_AS(hg::json::parse(std::string(200000, '[') + std::string(200000, ']')),
                  std::runtime_error);
}

// fuzz_cli: its own check expected every parse to plan a .png, but --diagnose renders and
// writes nothing, so parse returns before the output is set (the harness now skips it, as
// it skips --help). Found as the argv "--diagnose".
// fuzz_cli: the same for --about, which prints one line and writes nothing. Found as the
// argv "--about".
TEST_CASE("fuzz finding: --about alone parses, as the about line and nothing else") {
  hg::CommandLine cli("00_test", "test");
  const char* argv[] = {"00_test", "--about"};
  const hg::CommonOptions common = cli.parse(2, argv);
  CHECK(common.about);
  CHECK_FALSE(common.help);
  CHECK_FALSE(common.diagnose);
}

TEST_CASE("fuzz finding: --diagnose alone parses, as the diagnosis and nothing else") {
  hg::CommandLine cli("00_test", "test");
  const char* argv[] = {"00_test", "--diagnose"};
  const hg::CommonOptions common = cli.parse(2, argv);
  CHECK(common.diagnose == hg::DiagnoseFormat::text);
  CHECK_FALSE(common.help);
}
