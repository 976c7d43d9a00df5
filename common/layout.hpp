// Where things go on the image: the caption band (title and formula) across the top, the
// matrix panel down the right, and the views a lesson splits the rest into, each with room
// for its heading. Every size is here, once, scaled with the image height (1 at 720 px)
// so that 1280x720 reads on a projector; --plain has no band, panel or headings.
#pragma once

#include <glm/glm.hpp>

namespace hg {

// Where a view is drawn: GL viewport, origin bottom-left, as glViewport takes it.
struct Viewport {
  int x = 0, y = 0, width = 0, height = 0;
};

class Layout {
 public:
  Layout(int width, int height, bool plain) : width_(width), height_(height), plain_(plain) {}

  int width() const { return width_; }
  int height() const { return height_; }
  bool plain() const { return plain_; }
  int px(double size_at_720p) const;  // a size of the 720p design at this image height

  int band() const;     // the caption band's height: title and formula; 0 with --plain
  int panel() const;    // the panel column's width (at most a third of the image)
  int heading() const;  // the room above a split view for its heading; 0 with --plain
  int margin() const;   // left margin of the title, formula and headings

  // What the views share: the image left of the panel, its full height (the caption band
  // lies over its top; cameras keep their subject below it).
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

}  // namespace hg
