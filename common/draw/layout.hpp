// Where things go on the image: the caption band (title and formula) across the top, the
// matrix panel, and the views a lesson splits the rest into, each with room for its
// heading. Every size is here, once, as a size of the 1280x720 design times scale(), so
// that 1280x720 reads on a projector and other sizes keep its proportions:
//   - a wide image (width >= height) keeps the panel down the right, scale
//     min(height/720, width/1280);
//   - a tall one (height > width) puts the panel across the bottom, below the picture, in
//     two or more columns of the design's width, scale min(width/840, height/1280).
// Captions need scale >= 0.5 (the smallest text 10 px high): 640x360 wide, 420x640 tall
// (captions_refused says so); --plain has no band, panel or headings, and serves any size.
#pragma once

#include <glm/glm.hpp>

#include <optional>
#include <string>

namespace hg {

// Where a view is drawn: GL viewport, origin bottom-left, as glViewport takes it.
struct Viewport {
  int x = 0, y = 0, width = 0, height = 0;
};

// A part of the image in image rows and columns (origin top-left), as the captions draw.
struct Area {
  int x = 0, y = 0, width = 0, height = 0;
  int right() const { return x + width; }
  int bottom() const { return y + height; }
};

class Layout {
 public:
  Layout(int width, int height, bool plain) : width_(width), height_(height), plain_(plain) {}

  int width() const { return width_; }
  int height() const { return height_; }
  bool plain() const { return plain_; }
  bool tall() const { return height_ > width_; }  // the panel goes below the picture
  double scale() const;                           // of the 1280x720 design (1 there)
  int px(double size_at_720p) const;              // a size of the design at this scale

  int band() const;     // the caption band's height: title and formula; 0 with --plain
  int heading() const;  // the room above a split view for its heading; 0 with --plain
  int margin() const;   // left margin of the title, formula and headings

  // The panel: the right column of a wide image, the bottom strip of a tall one; empty
  // with --plain.
  Area panel() const;
  // What the views share: the image less the panel (the caption band lies over its top;
  // cameras keep their subject below it).
  Viewport scene() const;

  // Baselines, in image rows (top-left origin).
  int title_baseline() const { return px(54); }
  int formula_baseline() const { return px(92); }
  // A view's heading: `top` is the view's top row, `band` the part of the caption band
  // over it (the band's height where the view reaches the top of the image, else 0).
  int heading_baseline(int top, int band) const { return top + band + px(30); }

 private:
  int width_, height_;
  bool plain_;
};

// The smallest sizes captions serve: "640x360, or 420x640 when taller than wide".
std::string captions_smallest();

// Why captions cannot be laid out legibly at width x height ("--size 64x64: captions need
// ..."), or nothing where they can. --plain needs no layout and takes any size.
std::optional<std::string> captions_refused(int width, int height);

// width x height, or where captions_refused it, the smallest size of that shape that
// captions serve (a live window this small shows that picture scaled down).
glm::ivec2 captions_size(int width, int height);

}  // namespace hg
