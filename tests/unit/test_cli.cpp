// The strict value parsers behind every lesson's command line (docs/LESSON_CONTRACT.md).
#include "base/error.hpp"
#include "lesson/cli.hpp"

#include <doctest/doctest.h>

using hg::Range;

namespace {
constexpr Range any{-1e9, 1e9};
}

TEST_CASE("cli: a plain decimal number parses") {
  CHECK(hg::parse_number("1.5", "--s", any) == 1.5);
  CHECK(hg::parse_number("-0.25", "--s", any) == -0.25);
  CHECK(hg::parse_number("2e-3", "--s", any) == 0.002);
}

TEST_CASE("cli: a decimal comma is rejected, not read as 1") {
  CHECK_THROWS_AS(hg::parse_number("1,5", "--s", any), hg::UsageError);
}

TEST_CASE("cli: trailing garbage is rejected") {
  CHECK_THROWS_AS(hg::parse_number("12abc", "--s", any), hg::UsageError);
  CHECK_THROWS_AS(hg::parse_number("1.5 ", "--s", any), hg::UsageError);
  CHECK_THROWS_AS(hg::parse_int("3.0", "--frames", any), hg::UsageError);
}

TEST_CASE("cli: NaN and infinities are rejected") {
  for (const char* text : {"nan", "NaN", "inf", "-inf", "infinity", "1e999"})
    CHECK_THROWS_AS(hg::parse_number(text, "--s", any), hg::UsageError);
}

TEST_CASE("cli: empty text and a lone sign are rejected") {
  CHECK_THROWS_AS(hg::parse_number("", "--s", any), hg::UsageError);
  CHECK_THROWS_AS(hg::parse_number("-", "--s", any), hg::UsageError);
  CHECK_THROWS_AS(hg::parse_number("+1", "--s", any), hg::UsageError);
}

TEST_CASE("cli: values outside the range are rejected, the bounds themselves accepted") {
  CHECK(hg::parse_number("4", "--t", {-4, 4}) == 4);
  CHECK(hg::parse_number("-4", "--t", {-4, 4}) == -4);
  CHECK_THROWS_AS(hg::parse_number("4.001", "--t", {-4, 4}), hg::UsageError);
  CHECK_THROWS_AS(hg::parse_int("0", "--frames", {1, 600}), hg::UsageError);
}

TEST_CASE("cli: the error names the option and the offending text") {
  try {
    hg::parse_number("12abc", "--fovy", any);
    FAIL("no error");
  } catch (const hg::UsageError& e) {
    CHECK(std::string(e.what()) == "--fovy: \"12abc\" is not a number");
    CHECK(e.code == hg::Exit::usage);
  }
}

TEST_CASE("cli: a vector needs exactly three strict numbers") {
  CHECK(hg::parse_vec3("1,-2,0.5", "--t", any) == glm::dvec3(1, -2, 0.5));
  CHECK_THROWS_AS(hg::parse_vec3("1,2", "--t", any), hg::UsageError);
  CHECK_THROWS_AS(hg::parse_vec3("1,2,3,4", "--t", any), hg::UsageError);
  CHECK_THROWS_AS(hg::parse_vec3("1,,3", "--t", any), hg::UsageError);
  CHECK_THROWS_AS(hg::parse_vec3("1,nan,3", "--t", any), hg::UsageError);
}

TEST_CASE("cli: a range with a gap at 0 refuses the numbers nearer 0 than its least") {
  const Range factor{-3, 3, 0.05};  // 09_decomposition's --s
  CHECK(hg::parse_number("0.05", "--s", factor) == 0.05);
  CHECK(hg::parse_number("-3", "--s", factor) == -3);
  for (const char* text : {"0.01", "-0.049", "0", "-0"})
    CHECK_THROWS_AS(hg::parse_number(text, "--s", factor), hg::UsageError);
  try {
    hg::parse_vec3("0.01,3,3", "--s", factor);
    FAIL("no error");
  } catch (const hg::UsageError& e) {  // the rule as --help prints it
    CHECK(std::string(e.what()) == "--s: \"0.01\" is outside [-3, -0.05] ∪ [0.05, 3]");
  }
}

TEST_CASE("cli: a direction as short as the smallest normal double is one, and kept exact") {
  // 1e-300 squared underflows to 0, so glm::length called these 0 (field report, issue 23).
  CHECK(hg::parse_direction("1e-150,1e-150,0", "--axis", any) == glm::dvec3(1e-150, 1e-150, 0));
  CHECK(hg::parse_direction("1e-300,1e-300,0", "--axis", any) == glm::dvec3(1e-300, 1e-300, 0));
  CHECK(hg::parse_direction("0,2.2250738585072014e-308,0", "--axis", any).y ==
        hg::shortest_direction);
  CHECK(hg::parse_direction("1,1e-320,0", "--axis", any).x == 1);  // a subnormal beside 1
}

TEST_CASE("cli: 0,0,0 has no direction; the error quotes what was typed") {
  for (const char* text : {"0,0,0", "-0,0e5,0.0"}) {
    try {
      hg::parse_direction(text, "--axis", any);
      FAIL("no error");
    } catch (const hg::UsageError& e) {
      CHECK(std::string(e.what()).rfind(
                "--axis: \"" + std::string(text) + "\" has no direction (", 0) == 0);
      CHECK(std::string(e.what()).find("at least 2.22507e-308") != std::string::npos);
    }
  }
}

TEST_CASE("cli: a direction shorter than the smallest normal double is refused, naming it") {
  // Its components lose digits as they are read: 1.4e-323 is read as 3 × 4.9e-324.
  try {
    hg::parse_direction("1e-323,1.4e-323,0", "--t", any);
    FAIL("no error");
  } catch (const hg::UsageError& e) {
    CHECK(std::string(e.what()).rfind(
              "--t: \"1e-323,1.4e-323,0\" is too short to give a direction (", 0) == 0);
    CHECK(std::string(e.what()).find("at least 2.22507e-308") != std::string::npos);
  }
}

TEST_CASE("cli: sizes are WIDTHxHEIGHT within [16, 16384]") {
  CHECK(hg::parse_size("320x180", "--size") == glm::ivec2(320, 180));
  CHECK_THROWS_AS(hg::parse_size("320", "--size"), hg::UsageError);
  CHECK_THROWS_AS(hg::parse_size("8x8", "--size"), hg::UsageError);
  CHECK_THROWS_AS(hg::parse_size("320x180x2", "--size"), hg::UsageError);
  CHECK_THROWS_AS(hg::parse_size("99999x10", "--size"), hg::UsageError);
}

TEST_CASE("cli: a choice must be one of the listed words") {
  CHECK(hg::parse_choice("hu", "--lang", {"en", "hu"}) == "hu");
  CHECK_THROWS_AS(hg::parse_choice("de", "--lang", {"en", "hu"}), hg::UsageError);
  CHECK_THROWS_AS(hg::parse_choice("HU", "--lang", {"en", "hu"}), hg::UsageError);
}

TEST_CASE("cli: --anim is gif, mp4, both in the order given, or none") {
  using List = std::vector<std::string>;
  CHECK(hg::parse_animations("gif") == List{"gif"});
  CHECK(hg::parse_animations("mp4,gif") == List{"mp4", "gif"});
  CHECK(hg::parse_animations("none").empty());
  for (const char* bad : {"", "webp", "gif,", ",gif", "gif,gif", "none,gif", "GIF", "gif mp4"})
    CHECK_THROWS_AS(hg::parse_animations(bad), hg::UsageError);
}

TEST_CASE("cli: a lesson option keeps its default unless given") {
  glm::dvec3 t{1, 2, 3};
  hg::CommandLine cli("00_test", "test");
  cli.option("--t", "X,Y,Z", "vector", t, {-5, 5});
  const char* argv[] = {"00_test", "--size", "64x32", "--plain"};
  const hg::CommonOptions common = cli.parse(4, argv);
  CHECK(t == glm::dvec3(1, 2, 3));
  CHECK(common.width == 64);
  CHECK(common.height == 32);
  CHECK(common.out == "out/00_test.png");
}

TEST_CASE("cli: a size too small for captions is a usage error, except with --plain") {
  // Captions need 640x360 (common/draw/layout.hpp); --plain may come before or after --size.
  const auto parses = [](std::vector<const char*> argv) {
    hg::CommandLine cli("00_test", "test");
    argv.insert(argv.begin(), "00_test");
    cli.parse(int(argv.size()), argv.data());
  };
  CHECK_THROWS_AS(parses({"--size", "64x64"}), hg::UsageError);
  CHECK_THROWS_AS(parses({"--size", "320x180"}), hg::UsageError);
  CHECK_NOTHROW(parses({"--size", "640x360"}));
  CHECK_NOTHROW(parses({"--size", "720x1280"}));
  CHECK_NOTHROW(parses({"--plain", "--size", "16x4096"}));
  CHECK_NOTHROW(parses({"--size", "16x16", "--plain"}));
}

TEST_CASE("cli: negative vector components are values, not options") {
  glm::dvec3 t{0.0};
  hg::CommandLine cli("00_test", "test");
  cli.option("--t", "X,Y,Z", "vector", t, {-5, 5});
  const char* argv[] = {"00_test", "--t", "-1,-2,-3"};
  cli.parse(3, argv);
  CHECK(t == glm::dvec3(-1, -2, -3));
}

TEST_CASE("cli: an unknown option is a usage error") {
  hg::CommandLine cli("00_test", "test");
  const char* argv[] = {"00_test", "--bogus"};
  CHECK_THROWS_AS(cli.parse(2, argv), hg::UsageError);
}

TEST_CASE("cli: --device with a backend that has no devices is a usage error") {
  hg::CommandLine cli("00_test", "test");
  const char* argv[] = {"00_test", "--backend", "osmesa", "--device", "0"};
  CHECK_THROWS_AS(cli.parse(5, argv), hg::UsageError);
}

TEST_CASE("cli: --out must name a .png") {
  hg::CommandLine cli("00_test", "test");
  const char* argv[] = {"00_test", "--out", "picture.jpg"};
  CHECK_THROWS_AS(cli.parse(3, argv), hg::UsageError);
}

TEST_CASE("cli: every bad common option is a one-line UsageError naming the option") {
  // The whole list, in-process: the parser is common to every lesson. The lessons'
  // contract test runs a few of them as programs (exit code, stderr, files).
  const std::vector<std::vector<const char*>> cases = {{"--bogus"},
                                                       {"--size", "100"},
                                                       {"--size", "10x10"},
                                                       {"--size", "1,5x9"},
                                                       {"--samples", "-1"},
                                                       {"--samples", "65"},
                                                       {"--samples", "12abc"},
                                                       {"--frames", "0"},
                                                       {"--frames", "nan"},
                                                       {"--fps", "inf"},
                                                       {"--fps", "0"},
                                                       {"--fps", "1e-400"},
                                                       {"--lang", "de"},
                                                       {"--lang", "en\nhu"},
                                                       {"--backend", "vulkan"},
                                                       {"--backend", "osmesa", "--device", "0"},
                                                       {"--device", "-1"},
                                                       {"--out", "picture.jpg"},
                                                       {"--out", ""},
                                                       {"--json", ""},
                                                       {"--json", "--plain"},
                                                       {"positional"}};
  for (const auto& args : cases) {
    std::vector<const char*> argv = {"00_test"};
    argv.insert(argv.end(), args.begin(), args.end());
    INFO(args[0] << (args.size() > 1 ? std::string(" ") + args[1] : ""));
    hg::CommandLine cli("00_test", "test");
    try {
      cli.parse(int(argv.size()), argv.data());
      FAIL("accepted");
    } catch (const hg::UsageError& e) {
      const std::string what = e.what();
      CHECK(what.find('\n') == std::string::npos);
      if (std::string(args[0]) != "positional") CHECK(what.find(args[0]) != std::string::npos);
    }
  }
}

TEST_CASE("cli: --diagnose asks for the text report, --diagnose=json for the JSON one") {
  hg::CommandLine cli("00_test", "test");
  const char* plain[] = {"00_test", "--diagnose"};
  CHECK(cli.parse(2, plain).diagnose == hg::DiagnoseFormat::text);
  hg::CommandLine again("00_test", "test");
  const char* json[] = {"00_test", "--diagnose=json"};
  CHECK(again.parse(2, json).diagnose == hg::DiagnoseFormat::json);
  hg::CommandLine neither("00_test", "test");
  const char* none[] = {"00_test"};
  CHECK_FALSE(neither.parse(1, none).diagnose.has_value());
}

TEST_CASE("cli: --diagnose takes no other option, and names the one given") {
  for (const char* other : {"--out", "--json", "--s", "--backend"}) {
    double s = 0;
    hg::CommandLine cli("00_test", "test");  // one parse each: parse() consumes the bindings
    cli.option("--s", "S", "shear factor", s, {-5, 5});
    const char* value = std::string(other) == "--backend" ? "osmesa" : "1";
    const char* argv[] = {"00_test", "--diagnose", other, value};
    INFO(other);
    try {
      cli.parse(4, argv);
      FAIL("accepted");
    } catch (const hg::UsageError& e) {
      CHECK(std::string(e.what()).find(std::string(other) + " was given") != std::string::npos);
    }
  }
}

TEST_CASE("cli: a --diagnose form other than --diagnose=json is a usage error") {
  // ArgParse alone would read "--diagnose:json" as --diagnose: it ignores what follows ':'.
  for (const char* form :
       {"--diagnose=xml", "--diagnose=", "--diagnose=text", "--diagnose:json", "--diagnosex"}) {
    hg::CommandLine cli("00_test", "test");
    const char* argv[] = {"00_test", form};
    INFO(form);
    CHECK_THROWS_AS(cli.parse(2, argv), hg::UsageError);
  }
}

// The helps below are the lessons' own (lessons/*/main.cpp), as declared.
TEST_CASE("cli: a control's label is its help's first clause, without \"the\"") {
  CHECK(hg::control_label("--phi",
                          "rotation angle φ, counter-clockwise seen from the axis' tip") ==
        "rotation angle φ");
  CHECK(hg::control_label("--point", "the vertex p in object space") ==
        "vertex p in object space");
  CHECK(hg::control_label("--h", "shear factor h of H_ij(h) (0: no shear) (default 0.5)") ==
        "shear factor h of H_ij(h)");
  CHECK(hg::control_label("--t", "second factor t; t ≠ 0 also shears") == "second factor t");
  CHECK(hg::control_label("--from", "key q0: rotation by DEG about the axis X,Y,Z") ==
        "key q0");
}

TEST_CASE("cli: a label keeps a list of symbols and a one-word heading whole") {
  CHECK(hg::control_label("--s", "scale factors s_x, s_y, s_z, each non-zero; an odd number") ==
        "scale factors s_x, s_y, s_z");
  CHECK(hg::control_label("--order", "two orders of T, R, S as products, left and right") ==
        "two orders of T, R, S as products");
  CHECK(hg::control_label("--separation", "stereo: eye separation") ==
        "stereo: eye separation");
}

TEST_CASE("cli: a choice whose help lists its values is labelled by its name") {
  CHECK(hg::control_label("--mode", "rigid skin, linear blend, or both side by side",
                          {"rigid", "blend", "both"}) == "mode");
  CHECK(hg::control_label("--axis", "the axis of the rotation R_i(φ)", {"x", "y", "z"}) ==
        "axis of the rotation R_i(φ)");
}

TEST_CASE("cli: a long label is cut at a word, at most 36 letters with the ellipsis") {
  // 41 letters before the colon; φ and … are one letter each, two and three bytes.
  CHECK(hg::control_label("--keys", "three or more keys instead of --from/--to: squad") ==
        "three or more keys instead of…");
  const std::string ten = "φφφφφφφφφφ";  // 10 letters, 20 bytes
  CHECK(hg::control_label("--x", ten + " " + ten + " " + ten + " φφφ") ==
        ten + " " + ten + " " + ten + " φφφ");  // 36 letters
  CHECK(hg::control_label("--x", ten + " " + ten + " " + ten + " φφφφ") ==
        ten + " " + ten + " " + ten + "…");
}
