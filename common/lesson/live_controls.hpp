// live_controls.hpp: a live window's controls (Dear ImGui), built from the option
// declarations, and the list of its keys.
#pragma once

#include "lesson/live_state.hpp"

#include <string>
#include <vector>

namespace hg {

// Dear ImGui's font and sizes at `scale`: DejaVu Sans with the glyphs of Hungarian and of
// the slides (ő ű, φ θ, × −, ∪ ∘ ′).
void set_ui_scale(float scale);

// The controls in a window of their own anchored bottom right in a `width` × `height`
// frame: the lesson's options, each labelled from its help with its name dimmed beside
// it (the help itself on hover), then the caption language, --plain and the progress
// with play/pause. A change goes through state.apply. With HOMOGEN_LIVE_LAYOUT set, each
// control's place is printed on stderr whenever it moves ("live: control --t at X,Y WxH",
// window pixels), so that a test can point at it.
void draw_controls(LiveState& state, const std::string& title,
                   const std::vector<CommandLine::Binding*>& options, int width, int height);

// The keys (? or F1), centred.
void draw_keys_help(LiveState& state, int width, int height);

}  // namespace hg
