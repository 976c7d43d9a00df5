// control_words.hpp: a live control's label in the slides' Hungarian. A lesson's option
// names its control in English, by its help (control_label: "rotation angle φ"); this
// file's table gives the same words as the lecture says them ("elforgatási szög φ"), so
// that the controls follow the captions' language. --help stays English.
#pragma once

#include "base/text.hpp"

#include <string>

namespace hg {

// The label in both languages: the table's Hungarian, or the English for both where the
// table has none (the lessons.hungarian tests fail on such a label, unless it has no
// words: "s_x, s_y, s_z").
Text in_both(const std::string& english);

}  // namespace hg
