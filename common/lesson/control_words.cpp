// control_words.cpp: the lessons' control labels in the slides' Hungarian.
#include "lesson/control_words.hpp"

#include <string_view>
#include <utility>

namespace hg {

namespace {

// English label (as control_label reads it from the help) → the slides' Hungarian.
constexpr std::pair<std::string_view, std::string_view> words[] = {
    {"vertex p in object space", "p csúcspont objektumtérben"},
    {"translation vector t", "t eltolásvektor"},
    {"axis of the rotation R_i(φ)", "az R_i(φ) forgatás tengelye"},
    {"rotation angle φ", "φ forgatási szög"},
    {"point p the axis goes through", "p pont, amelyen a tengely átmegy"},
    {"scale factors s_x, s_y, s_z", "s_x, s_y, s_z skálázási tényezők"},
    {"scale along a frame, X = F S(s) Fᵀ", "skálázás egy bázis mentén, X = F S(s) Fᵀ"},
    {"IJ of H_ij(s)", "a H_ij(s) indexei, ij"},
    {"shear factor s", "s nyírási tényező"},
    {"second factor t", "t második tényező"},
    {"translation vector t of T(t)", "T(t) eltolásvektora, t"},
    {"rotation angle φ of R", "R forgatási szöge, φ"},
    {"axis R turns about", "R forgatási tengelye"},
    {"scale factors of S(s)", "S(s) skálázási tényezői"},
    {"two orders of T, R, S as products", "T, R, S két sorrendje szorzatként"},
    {"IJ of H_ij(h)", "a H_ij(h) indexei, ij"},
    {"shear factor h of H_ij(h)", "H_ij(h) nyírási tényezője, h"},
    {"rotation angle φ of R = Ry(φ)", "R = Ry(φ) forgatási szöge, φ"},
    {"translation vector t of X = T(t) R", "X = T(t) R eltolásvektora, t"},
    {"mode", "mód"},
    {"vertical field of view φ", "φ függőleges látószög"},
    {"near plane distance N > 0", "a közeli sík távolsága, N > 0"},
    {"far plane distance F > N", "a távoli sík távolsága, F > N"},
    {"asymmetric frustum at the near plane", "aszimmetrikus csonka gúla a közeli síkon"},
    {"stereo: eye separation", "sztereó: a szemek távolsága"},
    {"stereo: distance of the shared…", "sztereó: a közös képernyő távolsága"},
    {"head h", "h, forgatás az y körül"},
    {"pitch p", "p, forgatás az x körül"},
    {"roll r", "r, forgatás a z körül"},
    {"translation t", "t eltolás"},
    {"rotation axis r", "r forgatási tengely"},
    {"rotation angle φ about r", "φ forgatási szög r körül"},
    {"scale factors", "skálázási tényezők"},
    {"shear H_ij(h) applied first, or none", "előbb alkalmazott H_ij(h) nyírás, vagy semmi"},
    {"shear factor h of --shear", "a --shear nyírási tényezője, h"},
    {"rotation axis u", "u forgatási tengely"},
    {"full turn θ = 2φ", "teljes elfordulás, θ = 2φ"},
    {"vector p turned by q p q^-1", "a q p q^-1 által forgatott p vektor"},
    {"key q0", "q0 kulcs"},
    {"key q1", "q1 kulcs"},
    {"slerp's t of a still", "a slerp t-je az állóképen"},
    {"interpolation beside slerp", "interpoláció a slerp mellett"},
    {"keys for squad, not --from/--to", "a squad kulcsai, --from/--to helyett"},
    {"direction s", "s irány"},
    {"direction t", "t irány"},
    {"elbow bend θ about z", "könyökhajlítás θ, a z körül"},
    {"forearm twist τ about its own axis", "az alkar csavarása τ, a saját tengelye körül"},
};

}  // namespace

Text in_both(const std::string& english) {
  for (const auto& [en, hu] : words)
    if (en == english) return {english, std::string(hu)};
  return english;
}

}  // namespace hg
