#include "layout.hpp"

#include <algorithm>
#include <cmath>

namespace hg {

int Layout::px(double size_at_720p) const {
  return int(std::lround(size_at_720p * height_ / 720.0));
}

int Layout::band() const { return plain_ ? 0 : px(110); }

int Layout::panel() const { return plain_ ? 0 : std::min(width_ / 3, px(420)); }

int Layout::heading() const { return plain_ ? 0 : px(40); }

int Layout::margin() const { return px(26); }

Viewport Layout::scene() const { return {0, 0, width_ - panel(), height_}; }

}  // namespace hg
