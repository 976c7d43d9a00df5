// live_keys.hpp: the keys of a live window's own (? or F1 lists them).
#pragma once

#include "lesson/live_state.hpp"
#include "lesson/live_window.hpp"

namespace hg {

// What `key` (GLFW_KEY_*) does: s marks a save (done once the picture is drawn), p
// predicts, l switches the language, h hides the controls, Space plays, ← → step, f is
// full screen, PageDown and PageUp open the next or previous lesson in this process at
// this place (execv), q and Escape close the window.
void press_key(LiveState& state, LiveWindow& window, int key);
// What a typed character does: ? lists the keys, + and - resize the controls.
void type_character(LiveState& state, unsigned character);

}  // namespace hg
