// Text on the image, drawn with FreeType into the read-back image: the lesson title, the slide
// formula, the matrix panel and labels at projected points, where the Layout puts them.
#pragma once

#include "math/slides.hpp"

#include <glm/glm.hpp>
#include "base/image.hpp"

#include <string>
#include <vector>

namespace hg {

// One entry of the panel on the right: a labelled matrix or a line of text.
struct PanelItem {
  std::string label;
  bool is_matrix = false;
  glm::dmat4 matrix{1.0};
  glm::vec3 colour;
  int size = 4;  // a matrix's rows and columns: 4, or 3 (its upper-left 3×3)
};

// Text near a pixel (top-left origin), e.g. an axis name at its arrow tip. A label goes
// to the free place nearest its point: beside it, clear of other text, of the caption band
// and of the drawn objects, on the side away from its view's centre where two are as near.
// A view's heading stays where it is put: its pixel is the start of its baseline.
struct Label {
  glm::dvec2 pixel;
  std::string text;
  glm::vec3 colour;
  bool heading = false;
  glm::dvec2 centre{0, 0};  // of the view it labels: "outward" points away from it
  int room = 0;             // a heading's width at most (its view's; 0: any): drawn smaller
};

// Where a piece of text ended up, in pixels (top-left origin): the box from the top of
// its tallest letters to the bottom of its descenders.
struct TextBox {
  std::string kind;  // "title", "formula", "heading", "label", "panel" (a line), "entry"
  std::string text;
  int x, y, width, height;
  bool overlaps(const TextBox& other) const {
    return x < other.x + other.width && other.x < x + width && y < other.y + other.height &&
           other.y < y + height;
  }
};

struct Caption {
  std::string title;    // "01 Translation"
  std::string formula;  // the slide formula, plain text
  std::vector<PanelItem> panel;
  std::vector<Label> labels;
};

// Draws title, formula, headings, labels and panel where the Layout puts them, and returns
// the box of every text drawn: title, formula, headings, labels, then the panel's, item by
// item ("panel": a matrix's label or a note; "entry": a matrix's 16 entries after its
// label, row by row). A title, formula or panel line too wide for its room, and a panel
// too long for its room, are drawn smaller to fit.
// `objects`: where objects were drawn, which labels keep clear of (none: labels avoid
// text only). ResourceError if the DejaVu fonts are missing. Text is UTF-8 (DejaVu has the
// Hungarian letters).
std::vector<TextBox> draw_caption(Image& image, const Caption& caption,
                                  const Coverage& objects = {});

// A matrix entry as the panel prints it, so it fits its column: two decimals (one from
// 10, none from 100, "-160"); a value that is not 0 but would read 0.00 (|x| < 0.005), or
// one of six digits or more (|x| >= 99999.5), in exponent form: "1.0e-09", "-1.2e+05". A
// value smaller than `noise` is taken for rounding error (cos 90° = 6e-17) and prints 0.00;
// pass 0 for a number that is never rounding error (a product of the options). No "-0.00".
std::string format_entry(double value, double noise = 1e-12);
// A point as the panel prints it: "(2.50, 1.50, -1.00)".
std::string format_point(const glm::dvec3& p);
// A window position in whole pixels (printf's %.0f): "(412, 305)".
std::string format_pixel(glm::dvec2 p);
// A homogeneous vector, w included: "(0.00, 1.00, 0.00, 0.00)".
std::string format_vector(const glm::dvec4& v);
// A quaternion as the JSON writes it, vector part first: "[0.20, 0.80, 0.28, 0.50]".
std::string format_quat(const slide::Quat& q);
// A rounding error or another tiny number: "4e-16" (digits = 0), "3.1e-04"; exactly 0 is "0".
std::string format_small(double x, int digits = 1);
// A number as a plain decimal of three significant digits where one fits (|x| in [0.01,
// 1000)): "0.894", "2.00", "-0.0123", "123"; otherwise as format_small(x, 2): "4.49e-14".
std::string format_number(double x);
// An angle in radians as the notes print it, in degrees: "40.0°" with one decimal, "25°"
// with none; halves round away from zero, and there is no "-0.0°".
std::string format_degrees(double radians, int decimals);
// Angles h, p, r (radians) as the notes print them: "(150°, 0°, -30°)" with no decimals.
std::string format_euler(double h, double p, double r, int decimals);

}  // namespace hg
