// Captions: panel number format, UTF-8 text (the Hungarian letters), captions in two languages.
#include "captions.hpp"
#include "text.hpp"

#include <doctest/doctest.h>

#include <OpenImageIO/imagebufalgo.h>

TEST_CASE("captions: matrix entries keep to their column width, without -0.00") {
  CHECK(hg::format_entry(0.5) == "0.50");
  CHECK(hg::format_entry(-0.001) == "0.00");
  CHECK(hg::format_entry(-11.0) == "-11.0");
  CHECK(hg::format_entry(-160.0) == "-160");
}

namespace {

OIIO::ImageBuf caption_image(const std::string& title) {
  OIIO::ImageBuf image(OIIO::ImageSpec(320, 180, 3, OIIO::TypeDesc::UINT8));
  hg::draw_caption(image, {title, "", {}, {}});
  return image;
}

}  // namespace

TEST_CASE("captions: a Hungarian letter is drawn as itself, not as its last UTF-8 byte") {
  // OIIO 2.4's render_text drew "á" (C3 A1) as "!" (0x21): the captions must not.
  const auto differ = [](const OIIO::ImageBuf& a, const OIIO::ImageBuf& b) {
    return OIIO::ImageBufAlgo::compare(a, b, 0.0f, 0.0f).maxerror > 0;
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
