// Captions: panel number format, UTF-8 text (the Hungarian letters), captions in two languages.
#include "base/subscript.hpp"
#include "base/text.hpp"
#include "draw/captions.hpp"

#include <doctest/doctest.h>

#include <cmath>

TEST_CASE("captions: matrix entries keep to their column width, without -0.00") {
  CHECK(hg::format_entry(0.5) == "0.50");
  CHECK(hg::format_entry(-11.0) == "-11.0");
  CHECK(hg::format_entry(-160.0) == "-160");
  CHECK(hg::format_entry(99999.0) == "99999");
  CHECK(hg::format_entry(-0.004) == "-4.0e-03");  // not "-0.00"
  CHECK(hg::format_entry(-0.0) == "0.00");
}

TEST_CASE("captions: an entry that is not 0 never reads 0.00, a huge one stays short") {
  // Issue 23: --s 1e-9,1e-9,1e-9 printed S as all 0.00, and 1e9 as "1000000000".
  CHECK(hg::format_entry(1e-9) == "1.0e-09");
  CHECK(hg::format_entry(-0.001) == "-1.0e-03");
  CHECK(hg::format_entry(0.00499) == "5.0e-03");
  CHECK(hg::format_entry(0.005) == "0.01");  // the smallest that two decimals show
  CHECK(hg::format_entry(1e9) == "1.0e+09");
  CHECK(hg::format_entry(99999.5) == "1.0e+05");  // "100000" would be six digits
  CHECK(hg::format_entry(-123456.0) == "-1.2e+05");
}

TEST_CASE("captions: rounding error prints 0.00, unless the caller says it cannot be one") {
  CHECK(hg::format_entry(std::cos(1.5707963267948966)) == "0.00");  // cos 90° = 6.1e-17
  CHECK(hg::format_entry(-1e-13) == "0.00");
  CHECK(hg::format_entry(1e-12) == "1.0e-12");     // the default noise bound is 1e-12
  CHECK(hg::format_entry(1e-27, 0) == "1.0e-27");  // a product of tiny factors is real
  CHECK(hg::format_entry(0.0, 0) == "0.00");
}

namespace {

hg::Image caption_image(const std::string& title) {
  hg::Image image(320, 180);
  hg::draw_caption(image, {title, "", {}, {}});
  return image;
}

}  // namespace

TEST_CASE("captions: a number reads plain where a plain number fits, in exponents where not") {
  CHECK(hg::format_number(0.8944) == "0.894");
  CHECK(hg::format_number(2.0) == "2.00");
  CHECK(hg::format_number(-0.01234) == "-0.0123");
  CHECK(hg::format_number(123.4) == "123");
  CHECK(hg::format_number(4.4948e-14) == "4.49e-14");
  CHECK(hg::format_number(0.0) == "0");
  CHECK(hg::format_number(2.5e6) == "2.50e+06");
}

TEST_CASE("captions: a Hungarian letter is drawn as itself, not as its last UTF-8 byte") {
  // OIIO 2.4's render_text drew "á" (C3 A1) as "!" (0x21): the captions must not.
  const auto differ = [](const hg::Image& a, const hg::Image& b) {
    return a.pixels != b.pixels;
  };
  CHECK(differ(caption_image("Eltolás"), caption_image("Eltol!s")));
  CHECK(differ(caption_image("ő"), caption_image("\x11")));
  CHECK_FALSE(differ(caption_image("Eltolás"), caption_image("Eltolás")));
}

TEST_CASE("text: one string is both languages; + joins language by language") {
  const hg::Text both = "p′ = T(t) p";
  CHECK(both.in("en") == "p′ = T(t) p");
  CHECK(both.in("hu") == "p′ = T(t) p");
  const hg::Text ring = hg::Text{"outer ring: ", "külső gyűrű: "} + "r = 30°";
  CHECK(ring.in("en") == "outer ring: r = 30°");
  CHECK(ring.in("hu") == "külső gyűrű: r = 30°");
  const hg::Text det = "det = 0.50" + hg::Text{": no rotation", ": nem forgatás"};
  CHECK(det.in("hu") == "det = 0.50: nem forgatás");
}

TEST_CASE("captions: superscript('q') draws M^q with a raised, smaller q, no caret") {
  // DejaVu has no superscript q: "^q" is drawn as a q at 0.7 of the size, raised.
  CHECK("M" + hg::superscript('q') == "M^q");
  auto title_width = [](const std::string& title) {
    hg::Image image(1280, 720);
    return hg::draw_caption(image, {title, "", {}, {}}).front().width;
  };
  CHECK(title_width("M^q") < title_width("Mq"));  // a caret drawn would make it wider
  CHECK(title_width("M^q") > title_width("M"));
}
