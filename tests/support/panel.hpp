// Readers of the text a captioned lesson drew, from its JSON "text" (docs/LESSON_CONTRACT.md):
// every box, the panel's lines, and the 16 entries printed after a matrix's label.
#pragma once

#include "draw/captions.hpp"  // hg::TextBox
#include "lesson.hpp"

#include <string>
#include <vector>

namespace hg::test {

// Every piece of text in a frame, in the order drawn: title, formula, headings, labels,
// then the panel's lines and entries.
inline std::vector<hg::TextBox> boxes(const hg::json::Value& frame) {
  std::vector<hg::TextBox> out;
  for (const hg::json::Value& t : frame.at("text")) {
    const hg::json::Value& b = t.at("box");
    out.push_back({t.at("kind").get<std::string>(), t.at("text").get<std::string>(),
                   b.at(0).get<int>(), b.at(1).get<int>(), b.at(2).get<int>(),
                   b.at(3).get<int>()});
  }
  return out;
}

// The entries that follow the panel line `label`, row by row: 16, or 9 for a 3×3; FAILs
// when there are none.
inline std::vector<std::string> entries_after(const hg::json::Value& frame,
                                              const std::string& label) {
  const std::vector<hg::TextBox> text = boxes(frame);
  for (size_t i = 0; i < text.size(); ++i)
    if (text[i].kind == "panel" && text[i].text == label) {
      std::vector<std::string> entries;
      for (size_t k = i + 1; k < text.size() && text[k].kind == "entry"; ++k)
        entries.push_back(text[k].text);
      REQUIRE((entries.size() == 16 || entries.size() == 9));
      return entries;
    }
  FAIL("no panel line " << label);
  throw;  // not reached: FAIL throws
}

// The panel's lines that label a matrix: those its entries follow.
inline std::vector<std::string> matrix_labels(const hg::json::Value& frame) {
  const std::vector<hg::TextBox> text = boxes(frame);
  std::vector<std::string> labels;
  for (size_t i = 0; i + 1 < text.size(); ++i)
    if (text[i].kind == "panel" && text[i + 1].kind == "entry") labels.push_back(text[i].text);
  return labels;
}

// The first panel line that starts with `start`, whole; "" when there is none, so that a
// CHECK against the expected line shows what the panel has instead.
inline std::string line_starting(const hg::json::Value& frame, const std::string& start) {
  for (const hg::TextBox& box : boxes(frame))
    if (box.kind == "panel" && box.text.rfind(start, 0) == 0) return box.text;
  return "";
}

// The text of the first box of `kind` ("title", "formula", ...); "" when there is none.
inline std::string text_of(const hg::json::Value& frame, const std::string& kind) {
  for (const hg::TextBox& box : boxes(frame))
    if (box.kind == kind) return box.text;
  return "";
}

// Whether any box of the frame, of any kind, holds `part` in its text.
inline bool has_text(const hg::json::Value& frame, const std::string& part) {
  for (const hg::TextBox& box : boxes(frame))
    if (box.text.find(part) != std::string::npos) return true;
  return false;
}

// Runs `lesson` captioned at `size` with `args`; returns its JSON (--out none: the
// captions are drawn, the picture is not encoded).
inline hg::json::Value captioned(const std::string& lesson, const std::string& size,
                                 const std::vector<std::string>& args = {}) {
  TempDir dir;
  std::vector<std::string> command = {
      hg::test::lesson(lesson),      "--size", size, "--out", "none", "--json",
      (dir.path / "x.json").string()};
  command.insert(command.end(), args.begin(), args.end());
  const Run r = run(command);
  REQUIRE_MESSAGE(r.exit_code == 0, r.err);
  return hg::json::parse(slurp(dir.path / "x.json"));
}

}  // namespace hg::test
