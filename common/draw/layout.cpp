// layout.cpp: every size on the image, as the 1280x720 design scaled.
#include "draw/layout.hpp"

#include <algorithm>
#include <cmath>

namespace hg {

namespace {

constexpr double smallest_scale = 0.5;  // the labels' 20 px at 720p are 10 px: still legible

// The design's size: 1280x720 with the panel on the right (420 px); a tall image fits two
// panel columns (2 x 420) across and 1280 rows down.
constexpr int wide_width = 1280, wide_height = 720, tall_width = 840, tall_height = 1280;

double scale_of(int width, int height) {
  return height > width ? std::min(width / double(tall_width), height / double(tall_height))
                        : std::min(height / double(wide_height), width / double(wide_width));
}

// "640x360": the design at the smallest scale.
std::string smallest(int width, int height) {
  return std::to_string(int(width * smallest_scale)) + "x" +
         std::to_string(int(height * smallest_scale));
}

}  // namespace

double Layout::scale() const { return scale_of(width_, height_); }

int Layout::px(double size_at_720p) const { return int(std::lround(size_at_720p * scale())); }

int Layout::band() const { return plain_ ? 0 : px(110); }

int Layout::heading() const { return plain_ ? 0 : px(40); }

int Layout::margin() const { return px(26); }

Area Layout::panel() const {
  if (plain_) return {width_, height_, 0, 0};
  // Tall: two columns of the design's matrices hold what the wide panel's one holds.
  if (tall()) return {0, height_ - px(400), width_, px(400)};
  return {width_ - px(420), 0, px(420), height_};
}

Viewport Layout::scene() const {
  const Area p = panel();
  if (tall()) return {0, p.height, width_, height_ - p.height};
  return {0, 0, width_ - p.width, height_};
}

std::string captions_smallest() {
  return smallest(wide_width, wide_height) + ", or " + smallest(tall_width, tall_height) +
         " when taller than wide";
}

glm::ivec2 captions_size(int width, int height) {
  const double grow = std::max(1.0, smallest_scale / scale_of(width, height));
  return {int(std::ceil(width * grow)), int(std::ceil(height * grow))};
}

std::optional<std::string> captions_refused(int width, int height) {
  if (scale_of(width, height) >= smallest_scale) return std::nullopt;
  return "--size " + std::to_string(width) + "x" + std::to_string(height) +
         ": captions need at least " + captions_smallest() +
         ", so that their smallest text is 10 px; use --plain for smaller images";
}

}  // namespace hg
