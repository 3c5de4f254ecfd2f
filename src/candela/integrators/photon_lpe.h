// Light path expressions on the eye side of `photon` and `sppm` (docs/LPE.md). Their automaton
// reads paths as written, from the light (Direction::kLightToEye): a photon's state covers L and
// the events of its path before the surface where it is used (photon/photon_tracer.h); the eye
// side appends that surface's lobe (D or G), the specular bounces between it and the eye, and E.
#pragma once

#include "candela/integrators/lpe_setup.h"
#include "candela/materials/bsdf.h"

namespace candela {

struct EyeChain {
  using State = lpe::Automaton::State;
  const lpe::Automaton* automaton = nullptr;  // null: no expressions
  int specular = 0;                           // delta bounces from the surface to the eye

  State close(State s) const {
    for (int i = 0; i < specular; ++i) s = automaton->step(s, lpe::Event::kSpecular);
    return automaton->step(s, lpe::Event::kEye);
  }
  // Adds c to the layers accepting a path whose light side reached state s (the surface's lobe
  // included), followed by this chain.
  void add(State s, const Color& c, Color* out) const {
    add_accepted(*automaton, close(s), c, out);
  }
  // The same for light arriving in state s_before and reflected by the surface's lobes, times
  // scale.
  void add_lobes(State s_before, const BsdfLobes& lobes, const Color& scale, Color* out) const {
    if (!is_black(lobes.diffuse))
      add(automaton->step(s_before, lpe::Event::kDiffuse), lobes.diffuse * scale, out);
    if (!is_black(lobes.glossy))
      add(automaton->step(s_before, lpe::Event::kGlossy), lobes.glossy * scale, out);
  }
  State light() const { return automaton->step(automaton->start(), lpe::Event::kLight); }
};

}  // namespace candela
