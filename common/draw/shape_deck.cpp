// shape_deck.cpp: a unit cube cut into a deck of cards along one axis.
#include "draw/shape_deck.hpp"

namespace hg::shape {

Mesh deck(slide::Axis j, glm::dvec3 centre, int cards) {
  Mesh m;
  const int k = slide::index(j);
  for (int c = 0; c < cards; ++c) {
    glm::vec3 card(centre), half(0.5f);
    card[k] = (card[k] - 0.5f) + (float(c) + 0.5f) / float(cards);  // from its bottom face up
    half[k] = 0.5f / float(cards);
    m.add_box(card, half, c % 2 ? glm::vec3(1.0f) : glm::vec3(0.8f));
  }
  return m;
}

}  // namespace hg::shape
