// Light path expressions along a path (docs/LPE.md): the one tracker of automaton states that
// every integrator that renders expressions uses. A path's events (E, S, D, G, L; lpe/lpe.h) step
// the automaton; where a path reaches light (an L event) its contribution is added to the
// output of every expression whose automaton accepts there. Two directions:
//   eye to light (`path`, `whitted`): LpeTracker follows the path from the eye, its throughput
//     split into parts by the state their events lead to. A vertex with a diffuse and a glossy
//     lobe splits each part in two (f = f_D + f_G, both weighted by the same f / pdf sample),
//     so that every expression's layer is an unbiased estimate of exactly its paths and disjoint
//     expressions sum to the image. Parts in the same state are merged; dead ones dropped.
//   light to eye (`photon`, `sppm`): a photon carries its state from the light
//     (photon/photon_tracer.h); EyeChain appends the surface's lobe where it is used, the delta
//     bounces between that surface and the eye, and E.
#pragma once

#include <bit>
#include <vector>

#include "candela/lpe/lpe.h"
#include "candela/materials/bsdf.h"

namespace candela {

// Adds `c` to out[i] for every expression i that state `s` accepts.
inline void add_accepted(const lpe::Automaton& automaton, lpe::Automaton::State s, const Color& c,
                         Color* out) {
  for (uint64_t m = automaton.accepting(s); m != 0; m &= m - 1) out[std::countr_zero(m)] += c;
}

// Calls fn(event, part) for the diffuse (D) and glossy (G) parts of `lobes` that are not black.
template <class Fn>
void for_each_lobe(const BsdfLobes& lobes, Fn&& fn) {
  if (!is_black(lobes.diffuse)) fn(lpe::Event::kDiffuse, lobes.diffuse);
  if (!is_black(lobes.glossy)) fn(lpe::Event::kGlossy, lobes.glossy);
}

class LpeTracker {
 public:
  using State = lpe::Automaton::State;
  struct Part {
    State state;
    Color beta;
  };
  // The parts' storage, reused from path to path by one thread (no allocation once warm).
  struct Scratch {
    std::vector<Part> parts, next;
  };

  // A path in state s with throughput beta (a dead s: no parts). `out` has one entry per
  // expression of the automaton.
  LpeTracker(const lpe::Automaton& automaton, Color* out, Scratch* scratch, State s,
             const Color& beta)
      : a_(automaton), out_(out), parts_(scratch->parts), next_(scratch->next) {
    parts_.clear();
    if (s != lpe::Automaton::kDead) parts_.push_back({s, beta});
  }
  // The state of a path that has left the eye.
  static State at_eye(const lpe::Automaton& a) { return a.step(a.start(), lpe::Event::kEye); }

  bool empty() const { return parts_.empty(); }
  // Light reached right after the events so far, times `factor`.
  void light(const Color& factor) {
    for (const Part& p : parts_)
      add_accepted(a_, a_.step(p.state, lpe::Event::kLight), p.beta * factor, out_);
  }
  // Light reached through this vertex's lobes (next-event estimation): lobe f times `factor`.
  void light_through(const BsdfLobes& lobes, const Color& factor) {
    for (const Part& p : parts_)
      for_each_lobe(lobes, [&](lpe::Event e, const Color& f) {
        add_accepted(a_, a_.step(a_.step(p.state, e), lpe::Event::kLight), p.beta * f * factor,
                     out_);
      });
  }
  // Light reached through a scattering event in a medium (V, next-event estimation from a
  // medium vertex), times `factor`.
  void light_through_volume(const Color& factor) {
    for (const Part& p : parts_)
      add_accepted(a_, a_.step(a_.step(p.state, lpe::Event::kVolume), lpe::Event::kLight),
                   p.beta * factor, out_);
  }
  // A scattering event in a medium (V) of path weight `weight` (phase function / pdf).
  void volume(const Color& weight) {
    next_.clear();
    for (const Part& p : parts_) push(a_.step(p.state, lpe::Event::kVolume), p.beta * weight);
    parts_.swap(next_);
  }
  // A delta bounce of weight f |cos| / pdf.
  void specular(const Color& weight) {
    next_.clear();
    for (const Part& p : parts_) push(a_.step(p.state, lpe::Event::kSpecular), p.beta * weight);
    parts_.swap(next_);
  }
  // A non-delta bounce: the lobes of f at the sampled direction, times |cos| / pdf.
  void scatter(const BsdfLobes& lobes, double cos_over_pdf) {
    next_.clear();
    for (const Part& p : parts_)
      for_each_lobe(lobes, [&](lpe::Event e, const Color& f) {
        push(a_.step(p.state, e), p.beta * f * cos_over_pdf);
      });
    parts_.swap(next_);
  }
  void scale(const Color& s) {
    for (Part& p : parts_) p.beta *= s;
  }

 private:
  void push(State s, const Color& beta) {
    if (s == lpe::Automaton::kDead) return;
    for (Part& p : next_)
      if (p.state == s) {
        p.beta += beta;
        return;
      }
    next_.push_back({s, beta});
  }
  const lpe::Automaton& a_;
  Color* out_;
  std::vector<Part>& parts_;
  std::vector<Part>& next_;
};

// The eye side of a light-to-eye path: `specular` delta bounces from the surface to the eye.
struct EyeChain {
  using State = lpe::Automaton::State;
  const lpe::Automaton* automaton = nullptr;  // null: no expressions
  int specular = 0;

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
    for_each_lobe(lobes, [&](lpe::Event e, const Color& f) {
      add(automaton->step(s_before, e), f * scale, out);
    });
  }
  State light() const { return automaton->step(automaton->start(), lpe::Event::kLight); }
};

}  // namespace candela
