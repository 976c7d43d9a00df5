// text_report.hpp: a report as plain text, for a person at a terminal: a heading per
// section, then "name   value" lines whose long values wrap under the value, and items.
#pragma once

#include "base/split.hpp"  // hg::split: the words of a value

#include <algorithm>
#include <string>
#include <string_view>
#include <vector>

namespace hg {

// A heading per section, then "name   value" lines; long lists wrap under the value.
class TextReport {
 public:
  void heading(const std::string& text) { out_ += (out_.empty() ? "" : "\n") + text + "\n"; }
  void line(int indent, const std::string& name, const std::string& value) {
    std::string start = std::string(size_t(indent), ' ') + name;
    start.resize(std::max(start.size() + 2, value_column), ' ');
    wrapped(start, value, value_column);
  }
  void item(const std::string& text) { wrapped("  - ", text, 4); }  // a hint
  const std::string& str() const { return out_; }

 private:
  static constexpr size_t value_column = 34, width = 96;

  // `start`, then the words of `text`, wrapped at `width` under column `hang`.
  void wrapped(const std::string& start, const std::string& text, size_t hang);
  std::string out_;
};

}  // namespace hg
