// live_controls.cpp: a live window's controls, built from the option declarations.
#include "lesson/live_controls.hpp"

#include "base/split.hpp"

#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstdlib>
#include <map>

namespace hg {

namespace {

using Binding = CommandLine::Binding;

// With HOMOGEN_LIVE_LAYOUT: where the last item lies, printed when it moves.
void report_place(const std::string& name) {
  static const bool wanted = std::getenv("HOMOGEN_LIVE_LAYOUT") != nullptr;
  if (!wanted) return;
  static std::map<std::string, std::array<int, 4>> places;
  const ImVec2 min = ImGui::GetItemRectMin(), max = ImGui::GetItemRectMax();
  const std::array<int, 4> place = {int(min.x), int(min.y), int(max.x - min.x),
                                    int(max.y - min.y)};
  std::array<int, 4>& known = places[name];
  if (known == place) return;
  known = place;
  std::fprintf(stderr, "live: control %s at %d,%d %dx%d\n", name.c_str(), place[0], place[1],
               place[2], place[3]);
}

// After a control: its label, and its option's name dimmed, as the command line spells it.
void label(const char* text, const std::string& name) {
  ImGui::SameLine();
  ImGui::TextUnformatted(text);
  ImGui::SameLine();
  ImGui::TextDisabled("%s", name.c_str());
}

// The numbers of a vector or a list as the command line gives them: "1,0.5,0".
std::vector<double> numbers_of(const std::string& text) {
  std::vector<double> values;
  for (std::string_view part : split(text, ','))
    values.push_back(std::strtod(std::string(part).c_str(), nullptr));
  return values;
}

// One lesson option's control, by its declared kind; a change goes through state.apply.
void control(LiveState& state, Binding& option) {
  const std::string now = option.current();
  // An angle shows its unit: the declarations name angles DEG.
  const char* format = option.metavar == "DEG" ? "%.3g°" : "%.3g";
  switch (option.control) {
    case Control::number: {
      double value = std::strtod(now.c_str(), nullptr);
      if (ImGui::SliderScalar("##", ImGuiDataType_Double, &value, &option.range.lo,
                              &option.range.hi, format))
        state.apply(option, exact_text(value));
      break;
    }
    case Control::integer: {
      int value = std::atoi(now.c_str());
      if (ImGui::SliderInt("##", &value, int(option.range.lo), int(option.range.hi)))
        state.apply(option, std::to_string(value));
      break;
    }
    case Control::vector:
    case Control::list: {
      std::vector<double> values = numbers_of(now);
      if (ImGui::DragScalarN("##", ImGuiDataType_Double, values.data(), int(values.size()),
                             0.01f, &option.range.lo, &option.range.hi, format)) {
        std::string text;
        for (double v : values) text += (text.empty() ? "" : ",") + exact_text(v);
        state.apply(option, text);
      }
      break;
    }
    case Control::choice: {
      int chosen = int(std::find(option.choices.begin(), option.choices.end(), now) -
                       option.choices.begin());
      std::vector<const char*> names;
      for (const std::string& c : option.choices) names.push_back(c.c_str());
      if (ImGui::Combo("##", &chosen, names.data(), int(names.size())))
        state.apply(option, option.choices[size_t(chosen)]);
      break;
    }
    case Control::flag: {
      bool on = !now.empty();
      if (ImGui::Checkbox("##", &on)) state.apply(option, on ? "on" : "off");
      break;
    }
    case Control::text: {
      std::string& typed = state.edits.try_emplace(&option, now).first->second;
      char buffer[512];
      std::snprintf(buffer, sizeof buffer, "%s", typed.c_str());
      if (ImGui::InputText("##", buffer, sizeof buffer)) typed = buffer;
      if (ImGui::IsItemDeactivatedAfterEdit()) state.apply(option, typed);
      break;
    }
  }
  report_place(option.name);
}

}  // namespace

void set_ui_scale(float scale) {
  ImGuiIO& io = ImGui::GetIO();
  io.Fonts->Clear();
  static const ImWchar ranges[] = {0x0020, 0x00FF, 0x0100, 0x017F, 0x0370,
                                   0x03FF, 0x2000, 0x206F, 0x2070, 0x209F,
                                   0x2190, 0x21FF, 0x2200, 0x22FF, 0};
  if (!io.Fonts->AddFontFromFileTTF("/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf",
                                    15.0f * scale, nullptr, ranges))
    io.Fonts->AddFontDefault();
  ImGui_ImplOpenGL3_DestroyFontsTexture();
  ImGui_ImplOpenGL3_CreateFontsTexture();
  ImGuiStyle style;
  ImGui::StyleColorsLight(&style);
  style.Alpha = 0.94f;
  style.ScaleAllSizes(scale);
  ImGui::GetStyle() = style;
}

void draw_controls(LiveState& state, const std::string& title,
                   const std::vector<Binding*>& options, int width, int height) {
  const float margin = 8 * state.ui_scale;
  // Anchored bottom right, over the panel's foot, however its size changes: the title,
  // the formula and the scene stay in sight.
  ImGui::SetNextWindowPos(ImVec2(float(width) - margin, float(height) - margin),
                          ImGuiCond_Always, ImVec2(1, 1));
  ImGui::Begin(title.c_str(), nullptr, ImGuiWindowFlags_AlwaysAutoResize);
  const bool hu = state.hungarian();

  // A double rounded to the three decimals shown: the command reads --progress 0.236.
  double shown = state.progress.value_or(1.0);
  static constexpr double start = 0, end = 1;
  if (ImGui::SliderScalar("##progress", ImGuiDataType_Double, &shown, &start, &end, "%.3f")) {
    state.progress = shown, state.playing = false, state.dirty = true;
  }
  report_place("--progress");
  ImGui::SameLine();
  if (ImGui::Button(state.playing ? (hu ? "szünet" : "pause") : (hu ? "lejátszás" : "play")))
    state.play(!state.playing);
  report_place("play");
  label(hu ? "haladás" : "progress", "--progress");

  int language = hu;
  const char* languages[] = {"English", "magyar"};
  if (ImGui::Combo("##lang", &language, languages, 2)) {
    state.options.lang = language ? "hu" : "en";
    state.dirty = true;
  }
  report_place("--lang");
  label(hu ? "feliratok nyelve" : "caption language", "--lang");
  if (ImGui::Checkbox("##plain", &state.options.plain)) state.dirty = true;
  report_place("--plain");
  label(hu ? "csak az objektumok" : "objects only", "--plain");
  ImGui::Separator();

  for (Binding* option : options) {
    ImGui::PushID(option);
    ImGui::BeginGroup();
    control(state, *option);
    label(option->label.in(hu ? "hu" : "en").c_str(), option->name);
    ImGui::EndGroup();
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip("%s %s: %s", option->name.c_str(), option->metavar.c_str(),
                        option->help.c_str());
    ImGui::PopID();
  }
  if (state.predicting)
    ImGui::TextColored(
        ImVec4(0.85f, 0.45f, 0.05f, 1), "%s",
        hu ? "Mi fog történni? (p: megmutatja)" : "What will happen? (p shows it)");
  if (!state.error.empty())
    ImGui::TextColored(ImVec4(0.75f, 0.1f, 0.1f, 1), "%s", state.error.c_str());
  ImGui::TextDisabled(hu ? "? billentyűk   s mentés   h elrejtés" : "? keys   s save   h hide");
  ImGui::End();
}

void draw_keys_help(LiveState& state, int width, int height) {
  static constexpr const char* keys =
      "s  save the picture (and print the command that renders it)\n"
      "p  predict, then show: the start, without the panel, until p again\n"
      "l  caption language: English / magyar\n"
      "h  hide or show the controls\n"
      "Space  play or pause the animation;  Left / Right  step it\n"
      "f  full screen\n"
      "PageDown / PageUp  the next or previous lesson\n"
      "+ / -  larger or smaller controls\n"
      "? or F1  these keys;  q or Escape  quit";
  static constexpr const char* keys_hu =
      "s  a kép mentése (és a parancs, amely ugyanezt rajzolja)\n"
      "p  előbb tippelj, aztán nézd: a kezdet, a panel nélkül, amíg újra p\n"
      "l  a feliratok nyelve: English / magyar\n"
      "h  a vezérlők elrejtése vagy megjelenítése\n"
      "Szóköz  az animáció lejátszása vagy megállítása;  Bal / Jobb  léptetés\n"
      "f  teljes képernyő\n"
      "PageDown / PageUp  a következő vagy az előző lecke\n"
      "+ / -  nagyobb vagy kisebb vezérlők\n"
      "? vagy F1  ezek a billentyűk;  q vagy Escape  kilépés";
  ImGui::SetNextWindowPos(ImVec2(float(width) * 0.5f, float(height) * 0.5f), ImGuiCond_Always,
                          ImVec2(0.5f, 0.5f));
  ImGui::Begin(state.hungarian() ? "billentyűk###keys" : "keys###keys", &state.show_keys,
               ImGuiWindowFlags_AlwaysAutoResize);
  ImGui::TextUnformatted(state.hungarian() ? keys_hu : keys);
  ImGui::End();
}

}  // namespace hg
