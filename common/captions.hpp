// Text on the image, drawn with FreeType into the read-back image: the lesson title, the slide
// formula, the matrix panel and labels at projected points. Sizes scale with the image
// height so that 1280x720 reads on a projector.
#pragma once

#include <OpenImageIO/imagebuf.h>
#include <glm/glm.hpp>

#include <string>
#include <vector>

namespace hg {

// One entry of the panel on the right: a labelled 4x4 matrix or a line of text.
struct PanelItem {
  std::string label;
  bool is_matrix = false;
  glm::dmat4 matrix{1.0};
  glm::vec3 colour{0.0f};
};

// Text placed at a pixel (top-left origin), e.g. an axis name at its arrow tip.
struct Label {
  glm::dvec2 pixel;
  std::string text;
  glm::vec3 colour;
};

struct Caption {
  std::string title;    // "01 Translation"
  std::string formula;  // the slide formula, plain text
  std::vector<PanelItem> panel;
  std::vector<Label> labels;
};

// The width of the panel column for an image of this size (the 3D view gets the rest).
int panel_width(int width, int height);

// Draws labels, title, formula and panel. ResourceError if the DejaVu fonts are missing.
// Text is UTF-8 (DejaVu has the Hungarian letters).
void draw_caption(OIIO::ImageBuf& image, const Caption& caption);

// A matrix entry as the panel prints it: two decimals (one from 10, none from 100), so it
// fits its column; no "-0.00".
std::string format_entry(double value);
// A point as the panel prints it: "(2.50, 1.50, -1.00)".
std::string format_point(const glm::dvec3& p);
// An angle in radians as the notes print it, in degrees: "40.0°" with one decimal, "25°"
// with none; halves round away from zero, and there is no "-0.0°".
std::string format_degrees(double radians, int decimals);

}  // namespace hg
