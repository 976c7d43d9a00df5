// captions.cpp: the text on the image: title, formula, headings, labels placed, the panel.
#include "draw/captions.hpp"

#include "base/error.hpp"
#include "draw/layout.hpp"
#include "draw/palette.hpp"

#include <ft2build.h>
#include FT_FREETYPE_H

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <tuple>

namespace hg {

namespace {

// fonts-dejavu-core: has the Hungarian letters (ő, ű) and a monospace face for numbers.
constexpr const char* font_dir = "/usr/share/fonts/truetype/dejavu/";
const std::string sans = std::string(font_dir) + "DejaVuSans.ttf";
const std::string bold = std::string(font_dir) + "DejaVuSans-Bold.ttf";
const std::string mono = std::string(font_dir) + "DejaVuSansMono.ttf";

// Decodes UTF-8 (captions are Hungarian too: á, ő, ű, ⁻¹, −). OIIO 2.4's render_text
// cannot be used for this: its UTF-8 decoder keeps only the last byte of a sequence, so
// "á" comes out as "!". FreeType, which OIIO draws with, is called directly instead.
std::u32string decode_utf8(const std::string& text) {
  std::u32string out;
  for (size_t i = 0; i < text.size();) {
    const auto byte = static_cast<unsigned char>(text[i]);
    const int length = byte < 0x80 ? 1 : byte < 0xE0 ? 2 : byte < 0xF0 ? 3 : 4;
    char32_t code = length == 1 ? byte : byte & (0x7F >> length);
    for (int k = 1; k < length && i + size_t(k) < text.size(); ++k)
      code = (code << 6) | (static_cast<unsigned char>(text[i + size_t(k)]) & 0x3F);
    out += code;
    i += size_t(length);
  }
  return out;
}

// A glyph as FreeType renders it (hinted, 8-bit coverage), kept: hinting runs TrueType's
// bytecode, the largest share of a caption's time when every frame draws the same text.
struct Glyph {
  bool found = false;  // FT_Load_Char succeeded
  long advance = 0;    // 26.6 fixed point
  int left = 0, top = 0;
  unsigned rows = 0, width = 0;
  std::vector<unsigned char> coverage;  // rows × width
};

// The FreeType faces, loaded once per process, and the glyphs drawn so far.
class Fonts {
 public:
  Fonts() {
    if (FT_Init_FreeType(&library_)) throw ResourceError("cannot initialise FreeType");
  }
  ~Fonts() {
    for (auto& [path, face] : faces_) FT_Done_Face(face);
    FT_Done_FreeType(library_);
  }
  FT_Face face(const std::string& path, int pixels) {
    FT_Face& face = faces_[path];
    if (!face && FT_New_Face(library_, path.c_str(), 0, &face))
      throw ResourceError("font " + path + " is missing (Debian package fonts-dejavu-core)");
    FT_Set_Pixel_Sizes(face, 0, FT_UInt(pixels));
    return face;
  }
  const Glyph& glyph(const std::string& path, int pixels, char32_t c) {
    const auto key = std::make_tuple(path, pixels, c);
    if (const auto found = glyphs_.find(key); found != glyphs_.end()) return found->second;
    FT_Face f = face(path, pixels);
    Glyph g;
    g.found = !FT_Load_Char(f, c, FT_LOAD_RENDER);
    if (g.found) {
      const FT_GlyphSlot slot = f->glyph;
      g.advance = slot->advance.x;
      g.left = slot->bitmap_left, g.top = slot->bitmap_top;
      g.rows = slot->bitmap.rows, g.width = slot->bitmap.width;
      for (unsigned row = 0; row < g.rows; ++row) {
        const unsigned char* line = slot->bitmap.buffer + row * unsigned(slot->bitmap.pitch);
        g.coverage.insert(g.coverage.end(), line, line + g.width);
      }
    }
    return glyphs_.emplace(key, std::move(g)).first->second;
  }

 private:
  FT_Library library_ = nullptr;
  std::map<std::string, FT_Face> faces_;
  std::map<std::tuple<std::string, int, char32_t>, Glyph> glyphs_;
};

Fonts& fonts() {
  static Fonts instance;
  return instance;
}

// A character of a caption as drawn: "^q" (hg::superscript) is one q, raised and smaller,
// the slides' M^q; DejaVu has no superscript q to write it with.
struct Character {
  char32_t c;
  bool raised;
};

std::vector<Character> characters(const std::string& text) {
  const std::u32string codes = decode_utf8(text);
  std::vector<Character> out;
  for (size_t i = 0; i < codes.size(); ++i) {
    const bool raised = codes[i] == U'^' && i + 1 < codes.size() && codes[i + 1] != U' ';
    out.push_back({codes[i + (raised ? 1 : 0)], raised});
    i += raised ? 1 : 0;
  }
  return out;
}

constexpr double raised_size = 0.7;    // of the text's size
constexpr double raised_above = 0.38;  // the raised baseline over the text's, of its size

struct Painter {
  Image& image;
  double scale;  // of the 1280x720 design (Layout::scale), 1 there

  int px(double size) const { return int(std::lround(size * scale)); }
  // The pixel size a character is drawn at: smaller where raised.
  int px(double size, const Character& d) const {
    return px(d.raised ? size * raised_size : size);
  }

  // How far the face reaches above its baseline, in pixels.
  int ascender(const std::string& font, double size) {
    return int(fonts().face(font, px(size))->size->metrics.ascender >> 6);
  }

  // The box of `s` drawn with its baseline at (x, y): ascender to descender of the face.
  TextBox box_of(const std::string& kind, const std::string& s, int x, int y,
                 const std::string& font, double size) {
    const int above = ascender(font, size);
    const int below = int(-fonts().face(font, px(size))->size->metrics.descender >> 6);
    return {kind, s, x, y - above, width(s, font, size), above + below};
  }

  // Pen advance of `s` in pixels, to right-align numbers.
  int width(const std::string& s, const std::string& font, double size) {
    long advance = 0;
    for (const Character& d : characters(s))
      if (const Glyph& g = fonts().glyph(font, px(size, d), d.c); g.found) advance += g.advance;
    return int(advance >> 6);
  }

  // Draws `s` with its baseline at row y, starting at column x (right-aligned: ending).
  void text(int x, int y, const std::string& s, const std::string& font, double size,
            glm::vec3 colour, bool right_aligned = false) {
    if (right_aligned) x -= width(s, font, size);
    long pen = long(x) << 6;  // 26.6 fixed point
    for (const Character& d : characters(s)) {
      const Glyph& g = fonts().glyph(font, px(size, d), d.c);
      if (!g.found) continue;
      const int baseline = d.raised ? y - px(size * raised_above) : y;
      const int left = int(pen >> 6) + g.left, top = baseline - g.top;
      for (unsigned row = 0; row < g.rows; ++row)
        for (unsigned col = 0; col < g.width; ++col) {
          const int px_x = left + int(col), px_y = top + int(row);
          if (px_x < 0 || px_y < 0 || px_x >= image.width || px_y >= image.height) continue;
          const float a = g.coverage[row * g.width + col] / 255.0f;
          unsigned char* p = image.at(px_x, px_y);
          for (int ch = 0; ch < 3; ++ch)
            p[ch] = static_cast<unsigned char>(
                std::lround(p[ch] * (1 - a) + 255.0f * colour[ch] * a));
        }
      pen += g.advance;
    }
  }

  void box(int x0, int y0, int x1, int y1, glm::vec3 colour) {
    unsigned char rgb[3];
    for (int ch = 0; ch < 3; ++ch)
      rgb[ch] =
          static_cast<unsigned char>(std::lround(std::clamp(colour[ch], 0.0f, 1.0f) * 255.0f));
    for (int y = std::max(y0, 0); y < std::min(y1, image.height); ++y)
      for (int x = std::max(x0, 0); x < std::min(x1, image.width); ++x)
        std::copy(rgb, rgb + 3, image.at(x, y));
  }

  // "[ ... ]" brackets around a block of rows, drawn as thin bars.
  void brackets(int x0, int x1, int top, int bottom, glm::vec3 colour) {
    const int w = std::max(1, px(2)), tick = px(7);
    box(x0, top, x0 + w, bottom, colour);
    box(x0, top, x0 + tick, top + w, colour);
    box(x0, bottom - w, x0 + tick, bottom, colour);
    box(x1 - w, top, x1, bottom, colour);
    box(x1 - tick, top, x1, top + w, colour);
    box(x1 - tick, bottom - w, x1, bottom, colour);
  }
};

}  // namespace

std::string format_entry(double value, double noise) {
  // Two decimals, fewer for large entries, so that every entry fits its panel column; an
  // entry that would read 0.00 or need more than five digits is written 1.0e-09, 1.2e+05.
  const double size = std::abs(value);
  char text[32];
  if (size < noise) value = 0;
  if (value != 0 && (size < 0.005 || size >= 99999.5)) {
    std::snprintf(text, sizeof text, "%.1e", value);
    return text;
  }
  const int decimals = size >= 99.5 ? 0 : size >= 9.995 ? 1 : 2;
  std::snprintf(text, sizeof text, "%.*f", decimals, value == 0 ? 0.0 : value);
  return text;
}

std::string format_point(const glm::dvec3& p) {
  return "(" + format_entry(p.x) + ", " + format_entry(p.y) + ", " + format_entry(p.z) + ")";
}

std::string format_pixel(glm::dvec2 p) {
  char text[64];
  std::snprintf(text, sizeof text, "(%.0f, %.0f)", p.x, p.y);
  return text;
}

std::string format_vector(const glm::dvec4& v) {
  return "(" + format_entry(v.x) + ", " + format_entry(v.y) + ", " + format_entry(v.z) + ", " +
         format_entry(v.w) + ")";
}

std::string format_quat(const slide::Quat& q) {
  return "[" + format_entry(q.v.x) + ", " + format_entry(q.v.y) + ", " + format_entry(q.v.z) +
         ", " + format_entry(q.w) + "]";
}

std::string format_small(double x, int digits) {
  if (x == 0) return "0";
  char text[32];
  std::snprintf(text, sizeof text, "%.*e", digits, x);
  return text;
}

std::string format_number(double x) {
  if (!(std::abs(x) >= 0.01 && std::abs(x) < 999.5)) return format_small(x, 2);
  char text[32];
  std::snprintf(text, sizeof text, "%#.3g", x);
  std::string plain = text;
  if (plain.back() == '.') plain.pop_back();  // "123." from 123.4
  return plain;
}

std::string format_degrees(double radians, int decimals) {
  const double scale = std::pow(10.0, decimals);
  const double steps = std::round(glm::degrees(radians) * scale);
  char text[48];
  std::snprintf(text, sizeof text, "%.*f°", decimals, steps == 0 ? 0.0 : steps / scale);
  return text;
}

std::string format_euler(double h, double p, double r, int decimals) {
  return "(" + format_degrees(h, decimals) + ", " + format_degrees(p, decimals) + ", " +
         format_degrees(r, decimals) + ")";
}

namespace {

// The covered pixels of any box in O(1): a summed-area table of the coverage.
class CoverageSums {
 public:
  explicit CoverageSums(const Coverage& c)
      : width_(c.width),
        height_(c.height),
        sums_(c.covered.empty() ? 0 : size_t(c.width + 1) * (c.height + 1)) {
    if (sums_.empty()) return;
    for (int y = 0; y < height_; ++y)
      for (int x = 0; x < width_; ++x)
        at(x + 1, y + 1) =
            c.covered[size_t(y) * width_ + x] + at(x, y + 1) + at(x + 1, y) - at(x, y);
  }
  int count(const TextBox& b) const {
    if (sums_.empty()) return 0;
    const int x0 = std::clamp(b.x, 0, width_), x1 = std::clamp(b.x + b.width, 0, width_);
    const int y0 = std::clamp(b.y, 0, height_), y1 = std::clamp(b.y + b.height, 0, height_);
    return value(x1, y1) - value(x0, y1) - value(x1, y0) + value(x0, y0);
  }

 private:
  int& at(int x, int y) { return sums_[size_t(y) * (width_ + 1) + x]; }
  int value(int x, int y) const { return sums_[size_t(y) * (width_ + 1) + x]; }
  int width_, height_;
  std::vector<int> sums_;
};

// Places each label at the free place nearest its point: its box beside the point, `gap`
// away, then further out in steps of `step`, up to `reach`, in 16 directions; among places
// about as near, the side facing away from its view's centre first. "Free": inside the
// views' area, clear of the caption band, of every box placed before it and of the drawn
// objects, `gap` in from the views' edges, and `apart` from every other label (two labels
// side by side read as one: "S" beside "p" as "S p"). A label with no free place goes where it covers
// the fewest object pixels
// without covering text, or, without such a place either, right of its point.
void place_labels(std::vector<TextBox>& placed, const std::vector<TextBox>& labels,
                  const std::vector<Label>& of, Area views, int band, int gap, int apart,
                  int step, int reach, const Coverage& objects) {
  if (labels.empty()) return;  // no summed-area table to build
  const TextBox band_box{"band", "", 0, 0, views.right(), band};
  const CoverageSums covered(objects);
  struct Place {
    double cost;
    glm::dvec2 direction;  // from the point
    double distance;
  };
  for (size_t i = 0; i < labels.size(); ++i) {
    const glm::dvec2 point = of[i].pixel;
    const glm::dvec2 away = point - of[i].centre;
    const double outward = std::atan2(away.y, away.x);
    std::vector<Place> places;
    for (int r = gap; r <= reach; r += step)
      for (int k = 0; k < 16; ++k) {
        const double angle = outward + k * glm::pi<double>() / 8;
        const glm::dvec2 u{std::cos(angle), std::sin(angle)};
        // a sixteenth of a turn off the outward side costs as much as a step further out
        const double turn = std::min(k, 16 - k);
        places.push_back({r + turn * step / 2, u, double(r)});
      }
    std::stable_sort(places.begin(), places.end(),
                     [](const Place& a, const Place& b) { return a.cost < b.cost; });
    // The box whose edge or corner nearest the point lies `distance` along `direction`.
    auto box_at = [&](const Place& p) {
      TextBox box = labels[i];
      const double s = std::max(std::abs(p.direction.x), std::abs(p.direction.y));
      const glm::dvec2 centre =
          point + p.distance * p.direction +
          glm::dvec2(p.direction.x / s * box.width / 2, p.direction.y / s * box.height / 2);
      box.x = int(std::lround(centre.x - box.width / 2.0));
      box.y = int(std::lround(centre.y - box.height / 2.0));
      return box;
    };
    auto clear_of_text = [&](const TextBox& box) {
      const bool inside = box.x >= views.x + gap && box.x + box.width <= views.right() - gap &&
                          box.y >= 0 && box.y + box.height <= views.bottom() - gap;
      return inside && !box.overlaps(band_box) &&
             std::none_of(placed.begin(), placed.end(), [&](const TextBox& other) {
               if (other.kind != "label") return box.overlaps(other);
               const TextBox around{"",
                                    "",
                                    other.x - apart,
                                    other.y - apart,
                                    other.width + 2 * apart,
                                    other.height + 2 * apart};
               return box.overlaps(around);
             });
    };
    TextBox chosen = box_at({0, {1, 0}, double(gap)});
    int fewest = -1;
    for (const Place& p : places) {
      const TextBox box = box_at(p);
      if (!clear_of_text(box)) continue;
      const int n = covered.count(box);
      if (fewest < 0 || n < fewest) chosen = box, fewest = n;
      if (n == 0) break;
    }
    placed.push_back(chosen);
  }
}

// The largest size from `size` down to `smallest` (in steps of 0.5 at 720p) at which `s`
// is at most `room` pixels wide.
double fitted(Painter& paint, const std::string& s, const std::string& font, double size,
              double smallest, int room) {
  while (size > smallest && paint.width(s, font, size) > room) size -= 0.5;
  return size;
}

// A note in lines that fit `room` pixels at `size`, each after the first `indent` further
// in. Each line ends at the last break that keeps it inside its room, taken in this order
// where one lies past the line's middle: after a comma or semicolon (between the
// formulas of a list), before an operator (" = ", " + ", " − ", " · ", " × "), at any
// space. A piece with no break that fits stays whole (the caller draws it smaller).
std::vector<std::string> panel_lines(Painter& paint, std::string text, double size, int room,
                                     int indent) {
  static const std::vector<std::string> operators = {" = ", " + ", " − ", " · ", " × "};
  std::vector<std::string> lines;
  for (int here = room; paint.width(text, sans, size) > here; here = room - indent) {
    constexpr size_t none = std::string::npos;
    size_t after_comma = none, before_operator = none, space = none;
    for (size_t at = text.find(' ', 1); at != none; at = text.find(' ', at + 1)) {
      if (paint.width(text.substr(0, at), sans, size) > here) break;
      space = at;
      if (text[at - 1] == ',' || text[at - 1] == ';') after_comma = at;
      for (const std::string& op : operators)
        if (text.compare(at, op.size(), op) == 0) before_operator = at;
    }
    auto past_middle = [&](size_t at) {
      return at != none && paint.width(text.substr(0, at), sans, size) > here / 2;
    };
    const size_t cut = past_middle(after_comma)       ? after_comma
                       : past_middle(before_operator) ? before_operator
                                                      : space;
    if (cut == none) break;
    lines.push_back(text.substr(0, cut));
    text = text.substr(cut + 1);
  }
  lines.push_back(text);
  return lines;
}

// A piece of panel text as it is drawn: its box (x the left end), baseline, font and size.
struct PanelText {
  TextBox box;
  int baseline;
  const std::string* font;
  double size;
  glm::vec3 colour;
};

// One panel item laid out: its line, a matrix's entries (row by row) and brackets.
struct PanelPiece {
  std::vector<PanelText> text;
  bool brackets = false;
  int left = 0, right = 0, top = 0, bottom = 0;  // of the brackets
};

struct PanelDrawing {
  std::vector<PanelPiece> pieces;
  bool fits = true;  // every piece lies inside the panel
};

// The panel's items top to bottom in `columns` equal columns of `panel` (the next column
// when one is full), at the painter's scale.
PanelDrawing lay_out_panel(Painter& paint, const std::vector<PanelItem>& items, Area panel,
                           int columns) {
  PanelDrawing drawing;
  const int column_width = panel.width / columns;
  const int line = paint.px(30);  // panel line height
  int column = 0, y = panel.y + paint.px(48);
  for (const PanelItem& item : items) {
    // How far this item reaches below its first baseline: a line's descenders, or a
    // matrix's four rows and brackets.
    const int reach = item.is_matrix ? (item.size + 1) * line - paint.px(20) : paint.px(6);
    if (y + reach > panel.bottom() && y > panel.y + paint.px(48) && column + 1 < columns)
      ++column, y = panel.y + paint.px(48);
    const int left = panel.x + column * column_width + paint.px(22);
    const int room = panel.x + (column + 1) * column_width - left - paint.px(10);
    PanelPiece piece;
    // A line a little too wide for its column is drawn smaller, down to 18; a longer one
    // is broken into lines (panel_lines), and a piece that still will not fit is drawn
    // smaller, down to 15.
    const int indent = paint.px(24);
    const double whole = fitted(paint, item.label, sans, 21, 18, room);
    const bool breaks = paint.width(item.label, sans, whole) > room;
    const std::vector<std::string> lines =
        breaks ? panel_lines(paint, item.label, 21, room, indent)
               : std::vector<std::string>{item.label};
    for (size_t k = 0; k < lines.size(); ++k) {
      const int x = left + (k > 0 ? indent : 0);
      const double size =
          breaks ? fitted(paint, lines[k], sans, 21, 15, left + room - x) : whole;
      piece.text.push_back(
          {paint.box_of("panel", lines[k], x, y, sans, size), y, &sans, size, item.colour});
      y += line;
    }
    if (item.is_matrix) {
      const int top = y - paint.px(22), column_step = paint.px(84), gap = paint.px(8);
      for (int i = 0; i < item.size; ++i) {
        for (int j = 0; j < item.size; ++j) {
          // Right-aligned numbers: m_ij is row i, column j (GLM stores it at [j][i]); one
          // wider than its column is drawn smaller.
          const std::string entry = format_entry(item.matrix[j][i]);
          const int right = left + paint.px(4) + (j + 1) * column_step;
          const double entry_size = fitted(paint, entry, mono, 21, 8, column_step - gap);
          TextBox box = paint.box_of("entry", entry, right, y, mono, entry_size);
          box.x -= box.width;
          piece.text.push_back({box, y, &mono, entry_size, color::text});
        }
        y += line;
      }
      piece.brackets = true;
      piece.left = left, piece.right = left + paint.px(18) + item.size * column_step;
      piece.top = top, piece.bottom = y - paint.px(20);
      y += paint.px(22);
    }
    for (const PanelText& t : piece.text)
      if (t.box.x + t.box.width > panel.right() || t.box.y + t.box.height > panel.bottom())
        drawing.fits = false;
    drawing.pieces.push_back(std::move(piece));
  }
  return drawing;
}

}  // namespace

std::vector<TextBox> draw_caption(Image& image, const Caption& caption,
                                  const Coverage& objects) {
  const int width = image.width, height = image.height;
  const Layout layout(width, height, false);
  Painter paint{image, layout.scale()};
  const Area panel = layout.panel();
  // Labels, title and formula stay in the 3D views: left of the panel, or above it.
  const Area views = layout.tall() ? Area{0, 0, width, panel.y - paint.px(8)}
                                   : Area{0, 0, panel.x - paint.px(8), height};

  // Fixed text first: title, formula (each drawn smaller where it is too wide for the
  // views), headings; then the labels around them.
  const int room = views.right() - layout.margin();
  const double title_size = fitted(paint, caption.title, bold, 34, 24, room);
  const double formula_size = fitted(paint, caption.formula, sans, 22, 15, room);
  std::vector<TextBox> placed = {paint.box_of("title", caption.title, layout.margin(),
                                              layout.title_baseline(), bold, title_size),
                                 paint.box_of("formula", caption.formula, layout.margin(),
                                              layout.formula_baseline(), sans, formula_size)};
  std::vector<TextBox> labels;
  std::vector<Label> label_of;     // labels[i] is label_of[i]'s text
  std::vector<glm::vec3> colours;  // of placed[2...], in order
  std::vector<double> sizes;       // the same: a heading too wide for its view is smaller
  for (const Label& label : caption.labels)
    if (label.heading) {
      const double size =
          label.room > 0 ? fitted(paint, label.text, bold, 20, 14, label.room) : 20;
      placed.push_back(paint.box_of("heading", label.text, int(label.pixel.x),
                                    int(label.pixel.y), bold, size));
      colours.push_back(label.colour);
      sizes.push_back(size);
    }
  for (const Label& label : caption.labels)
    if (!label.heading) {
      labels.push_back(paint.box_of("label", label.text, 0, 0, bold, 20));
      label_of.push_back(label);
      colours.push_back(label.colour);
      sizes.push_back(20);
    }
  place_labels(placed, labels, label_of, views, layout.band(), paint.px(6), paint.px(12),
               paint.px(6), paint.px(120), objects);

  paint.text(layout.margin(), layout.title_baseline(), caption.title, bold, title_size,
             color::text);
  paint.text(layout.margin(), layout.formula_baseline(), caption.formula, sans, formula_size,
             color::muted);
  for (size_t i = 2; i < placed.size(); ++i)
    paint.text(placed[i].x, placed[i].y + paint.ascender(bold, sizes[i - 2]), placed[i].text,
               bold, sizes[i - 2], colours[i - 2]);

  // The panel: one column on a wide image; on a tall one as many as the design's width
  // fits across. A panel too long for its room is drawn smaller (5% at a time, down to
  // half size) rather than past its edge.
  const int columns = layout.tall() ? std::max(1, panel.width / layout.px(420)) : 1;
  Painter panel_paint{image, layout.scale()};
  PanelDrawing drawing = lay_out_panel(panel_paint, caption.panel, panel, columns);
  while (!drawing.fits && panel_paint.scale > layout.scale() / 2) {
    panel_paint.scale *= 0.95;
    drawing = lay_out_panel(panel_paint, caption.panel, panel, columns);
  }
  paint.box(panel.x, panel.y, panel.right(), panel.bottom(), color::panel);
  for (const PanelPiece& piece : drawing.pieces) {
    for (const PanelText& t : piece.text) {
      panel_paint.text(t.box.x, t.baseline, t.box.text, *t.font, t.size, t.colour);
      placed.push_back(t.box);
    }
    if (piece.brackets)
      panel_paint.brackets(piece.left, piece.right, piece.top, piece.bottom, color::text);
  }
  return placed;
}

}  // namespace hg
