#include "candela/radiosity/hierarchical.h"

#include <tbb/blocked_range.h>

#include <algorithm>
#include <chrono>

#include "candela/core/log.h"
#include "candela/core/render_control.h"
#include "candela/core/rng.h"
#include "candela/core/tbb_loops.h"
#include "candela/radiosity/polygon_form_factor.h"
#include "candela/radiosity/raycast_form_factor.h"

namespace candela {

namespace {

constexpr double kLinkSumSlack = 0.25;

// Signed distances of a's corners from b's plane: whether any is in front, whether all are.
struct PlaneSide {
  bool any_front = false, all_front = true;
};
PlaneSide plane_side(const Element& a, const Element& b) {
  PlaneSide s;
  const auto c = a.corners();
  const double tiny = 1e-9 * std::sqrt(a.area + b.area);
  for (int i = 0; i < a.corner_count(); ++i) {
    const double d = glm::dot(b.normal, c[static_cast<size_t>(i)] - b.origin);
    s.any_front = s.any_front || d > tiny;
    s.all_front = s.all_front && d >= -tiny;
  }
  return s;
}

}  // namespace

HierarchicalRadiosity::HierarchicalRadiosity(const PatchMesh& mesh, const Accel& accel,
                                             std::span<const Color> direct_irradiance,
                                             const HierarchicalOptions& options)
    : mesh_(mesh),
      accel_(accel),
      options_(options),
      rule_(&gauss_legendre(std::max(1, options.quadrature_order))) {
  const size_t n = mesh.elements().size();
  B_.assign(n, Color(0.0));
  H_gather_.assign(n, Color(0.0));
  H_direct_.assign(n, Color(0.0));
  H_leaf_.assign(n, Color(0.0));
  for (int i = 0; i < mesh.leaf_count(); ++i)
    H_direct_[static_cast<size_t>(mesh.leaves()[static_cast<size_t>(i)])] =
        direct_irradiance[static_cast<size_t>(i)];
  // Leaves: B = E + rho H_direct; inner nodes the area average (children follow parents).
  for (size_t i = n; i-- > 0;) {
    const Element& e = mesh.element(static_cast<int>(i));
    if (e.first_child < 0) {
      B_[i] = mesh.exitance()[i] + mesh.reflectance()[i] * H_direct_[i];
      continue;
    }
    Color b(0.0), h(0.0);
    for (int c = 0; c < 4; ++c) {
      const size_t k = static_cast<size_t>(e.first_child + c);
      b += mesh.element(static_cast<int>(k)).area * B_[k];
      h += mesh.element(static_cast<int>(k)).area * H_direct_[k];
    }
    B_[i] = b / e.area;
    H_direct_[i] = h / e.area;
  }
}

void HierarchicalRadiosity::refine(int r, int s, double eps, std::vector<HierarchicalLink>& out,
                                   uint64_t& evals, uint64_t& rays) const {
  const Element& er = mesh_.element(r);
  const Element& es = mesh_.element(s);
  const PlaneSide rs = plane_side(er, es), sr = plane_side(es, er);
  if (!rs.any_front || !sr.any_front) return;  // they cannot see each other
  const bool r_split = er.first_child >= 0, s_split = es.first_child >= 0;
  const auto split_source = [&] {
    for (int c = 0; c < 4; ++c) refine(r, es.first_child + c, eps, out, evals, rays);
  };
  const auto split_receiver = [&] {
    for (int c = 0; c < 4; ++c) refine(er.first_child + c, s, eps, out, evals, rays);
  };
  // Straddling pairs: split the one that straddles (HSA's estimate assumes each is wholly in
  // front of the other).
  if (!rs.all_front && r_split) return split_receiver();
  if (!sr.all_front && s_split) return split_source();
  ++evals;
  // The receiver's tensor Gauss rule (element_quadrature, inlined: this is the hot loop).
  const GaussRule& g = *rule_;
  double f = 0.0;
  for (size_t a = 0; a < g.nodes.size(); ++a)
    for (size_t b = 0; b < g.nodes.size(); ++b) {
      const double s_ = g.nodes[a], t = g.nodes[b], w = g.weights[a] * g.weights[b];
      const Vec3 x = er.triangle ? er.point(s_, (1.0 - s_) * t) : er.point(s_, t);
      f += (er.triangle ? 2.0 * (1.0 - s_) * w : w) * element_point_form_factor(x, er.normal, es);
    }
  if (f <= 0.0) return;
  // The oracle of HSA section 3 takes the larger of F_rs and F_sr = F_rs A_r / A_s
  // (reciprocity): a large receiver linked to a small source is as inaccurate as the reverse
  // (F varies across the receiver), and is cured by splitting the receiver. Weighted by the
  // radiosity it carries (BF refinement, HSA section 4.3).
  const double f_max = std::max(f, f * er.area / es.area);
  const Color rho = mesh_.reflectance()[static_cast<size_t>(r)];
  const double bf = max_component(rho * B_[static_cast<size_t>(s)]) * f_max;
  if (bf > eps && (r_split || s_split)) {
    if (s_split && (es.area >= er.area || !r_split)) return split_source();
    return split_receiver();
  }
  double v = 1.0;
  if (options_.visibility_rays > 0) {
    const uint64_t seed = hash_combine(
        options_.seed, hash_combine(static_cast<uint64_t>(r), static_cast<uint64_t>(s)));
    v = visibility_fraction(accel_, er, es, options_.visibility_rays, seed);
    rays += static_cast<uint64_t>(options_.visibility_rays);
  }
  if (v > 0.0) out.push_back({r, s, static_cast<float>(f * v), static_cast<float>(f)});
}

void HierarchicalRadiosity::index_links() {
  std::stable_sort(
      links_.begin(), links_.end(),
      [](const HierarchicalLink& a, const HierarchicalLink& b) { return a.receiver < b.receiver; });
  link_begin_.assign(mesh_.elements().size() + 1, 0);
  for (const HierarchicalLink& l : links_) ++link_begin_[static_cast<size_t>(l.receiver) + 1];
  for (size_t i = 1; i < link_begin_.size(); ++i) link_begin_[i] += link_begin_[i - 1];
  // A leaf's links and its ancestors' cover its hemisphere at most once: sum F <= 1 (Cohen &
  // Wallace 1993 chapter 4, the rows of a closed enclosure sum to 1). Unoccluded links
  // (visibility_rays 0, form_factors analytic) of an enclosure with occluders count hidden
  // surfaces too and exceed it by far, which makes the system gain energy (the Cornell box with
  // its boxes diverged); there the gathered irradiance of a leaf whose sum exceeds 1 by more
  // than kLinkSumSlack is scaled by 1 / sum F, as a row of the matrix would be normalised. Links
  // with visibility are left as they are: their sums exceed 1 only by the quadrature error of
  // neighbouring elements, which the scaling would turn into a loss.
  leaf_scale_.assign(mesh_.elements().size(), 1.0);
  if (options_.visibility_rays > 0) return;
  for (int leaf : mesh_.leaves()) {
    double f = 0.0;
    for (int e = leaf; e >= 0; e = mesh_.element(e).parent)
      for (size_t l = link_begin_[static_cast<size_t>(e)];
           l < link_begin_[static_cast<size_t>(e) + 1]; ++l)
        f += links_[l].form_factor;
    // Up to kLinkSumSlack above 1 is taken as the links' own error near edges (coarse links
    // give every leaf below their receiver its average form factor; with a slack of 0.05 the
    // refined closed-box tests lost up to 6 %), not hidden surfaces.
    if (f > 1.0 + kLinkSumSlack) leaf_scale_[static_cast<size_t>(leaf)] = 1.0 / f;
  }
}

Color HierarchicalRadiosity::gather(int e) const {
  Color h(0.0);
  for (size_t l = link_begin_[static_cast<size_t>(e)]; l < link_begin_[static_cast<size_t>(e) + 1];
       ++l)
    h += static_cast<double>(links_[l].form_factor) * B_[static_cast<size_t>(links_[l].source)];
  return h;
}

Color HierarchicalRadiosity::push_pull(int e, const Color& h_down, double& max_change) {
  const size_t i = static_cast<size_t>(e);
  const Element& el = mesh_.element(e);
  const Color h = h_down + H_gather_[i];
  Color b;
  if (el.first_child < 0) {
    H_leaf_[i] = leaf_scale_[i] * h + H_direct_[i];
    b = mesh_.exitance()[i] + mesh_.reflectance()[i] * H_leaf_[i];
    max_change = std::max(max_change, max_component(glm::abs(b - B_[i])));
  } else {
    Color sum(0.0);
    for (int c = 0; c < 4; ++c)
      sum += mesh_.element(el.first_child + c).area * push_pull(el.first_child + c, h, max_change);
    b = sum / el.area;
  }
  B_[i] = b;
  return b;
}

double HierarchicalRadiosity::sweep(bool gauss_seidel) {
  const std::vector<int>& roots = mesh_.roots();
  const size_t n = mesh_.elements().size();
  if (!gauss_seidel) {
    tbb_parallel_for(tbb::blocked_range<size_t>(0, n, 1024),
                     [&](const tbb::blocked_range<size_t>& r) {
                       for (size_t e = r.begin(); e != r.end(); ++e)
                         H_gather_[e] = gather(static_cast<int>(e));
                     });
    std::vector<double> change(roots.size(), 0.0);
    tbb_parallel_for(size_t(0), roots.size(),
                     [&](size_t k) { push_pull(roots[k], Color(0.0), change[k]); });
    return *std::max_element(change.begin(), change.end());
  }
  // Block Gauss-Seidel: each root's tree gathers with the newest radiosities, then pushes.
  double change = 0.0;
  std::vector<int> stack;
  for (int root : roots) {
    stack.assign(1, root);
    while (!stack.empty()) {
      const int e = stack.back();
      stack.pop_back();
      H_gather_[static_cast<size_t>(e)] = gather(e);
      const Element& el = mesh_.element(e);
      if (el.first_child >= 0)
        for (int c = 0; c < 4; ++c) stack.push_back(el.first_child + c);
    }
    push_pull(root, Color(0.0), change);
  }
  return change;
}

HierarchicalResult HierarchicalRadiosity::solve(const std::atomic<bool>* cancel) {
  if (!cancel) cancel = current_stop_flag();  // Ctrl-C or --time (core/render_control.h)
  const auto t0 = std::chrono::steady_clock::now();
  HierarchicalResult result;
  const std::vector<int>& roots = mesh_.roots();
  // The scale of the error tolerance: the mean radiosity (emitted and directly lit) over all
  // surfaces, i.e. total power / total area. Relative to the brightest radiosity (a small lamp
  // is 100 times brighter than the walls it lights) interreflection would go unrefined.
  double power = 0.0, area = 0.0;
  for (int root : roots) {
    power += mesh_.element(root).area * max_component(B_[static_cast<size_t>(root)]);
    area += mesh_.element(root).area;
  }
  const double eps = options_.bf_epsilon * (area > 0.0 ? power / area : 0.0);

  // Initial links between every pair of roots, refined by the BF oracle.
  std::vector<std::vector<HierarchicalLink>> per_root(roots.size());
  std::vector<uint64_t> evals(roots.size(), 0), rays(roots.size(), 0);
  tbb_parallel_for(size_t(0), roots.size(), [&](size_t k) {
    if (cancel && cancel->load()) return;
    const int r = roots[k];
    for (int s : roots)
      if (mesh_.element(s).surface != mesh_.element(r).surface)
        refine(r, s, eps, per_root[k], evals[k], rays[k]);
  });
  for (size_t k = 0; k < roots.size(); ++k) {
    links_.insert(links_.end(), per_root[k].begin(), per_root[k].end());
    result.form_factors += evals[k];
    result.rays += rays[k];
  }
  index_links();

  for (int pass = 0;; ++pass) {
    double b_max = 0.0;
    for (int sweep_i = 0; sweep_i < options_.max_iterations; ++sweep_i) {
      if (cancel && cancel->load()) break;
      const double change = sweep(options_.gauss_seidel);
      ++result.iterations;
      b_max = 0.0;
      for (int leaf : mesh_.leaves())
        b_max = std::max(b_max, max_component(B_[static_cast<size_t>(leaf)]));
      result.residual = b_max > 0.0 ? change / b_max : change;
      if (result.residual <= options_.tolerance) break;
    }
    if (pass >= options_.max_refinements || (cancel && cancel->load())) break;
    // Re-refine with the new radiosities: links whose oracle now fails are split.
    const size_t chunk = 4096, chunks = (links_.size() + chunk - 1) / chunk;
    std::vector<std::vector<HierarchicalLink>> out(chunks);
    std::vector<uint64_t> split(chunks, 0), ev(chunks, 0), ry(chunks, 0);
    tbb_parallel_for(size_t(0), chunks, [&](size_t c) {
      for (size_t l = c * chunk; l < std::min(links_.size(), (c + 1) * chunk); ++l) {
        const HierarchicalLink& link = links_[l];
        const Element& er = mesh_.element(link.receiver);
        const Element& es = mesh_.element(link.source);
        const Color rho = mesh_.reflectance()[static_cast<size_t>(link.receiver)];
        const double f = link.unoccluded;
        const double bf = max_component(rho * B_[static_cast<size_t>(link.source)]) *
                          std::max(f, f * er.area / es.area);
        if (bf > eps && (er.first_child >= 0 || es.first_child >= 0)) {
          ++split[c];
          refine(link.receiver, link.source, eps, out[c], ev[c], ry[c]);
        } else {
          out[c].push_back(link);
        }
      }
    });
    uint64_t splits = 0;
    links_.clear();
    for (size_t c = 0; c < chunks; ++c) {
      links_.insert(links_.end(), out[c].begin(), out[c].end());
      splits += split[c];
      result.form_factors += ev[c];
      result.rays += ry[c];
    }
    index_links();
    log_info("radiosity: hierarchical pass {}: {} links split, {} links", pass + 1, splits,
             links_.size());
    if (splits == 0) break;
    ++result.refinements;
  }
  result.converged = result.residual <= options_.tolerance;
  result.links = links_.size();
  result.bytes =
      links_.capacity() * sizeof(HierarchicalLink) + link_begin_.capacity() * sizeof(size_t) +
      (B_.capacity() + H_gather_.capacity() + H_direct_.capacity() + H_leaf_.capacity()) *
          sizeof(Color);
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

std::vector<Color> HierarchicalRadiosity::leaf_radiosity() const {
  std::vector<Color> b;
  b.reserve(mesh_.leaves().size());
  for (int leaf : mesh_.leaves()) b.push_back(B_[static_cast<size_t>(leaf)]);
  return b;
}

std::vector<Color> HierarchicalRadiosity::leaf_irradiance_from_emission() const {
  std::vector<Color> h;
  h.reserve(mesh_.leaves().size());
  for (int leaf : mesh_.leaves()) {
    Color sum(0.0);
    for (int e = leaf; e >= 0; e = mesh_.element(e).parent)  // the leaf and its ancestors
      for (size_t l = link_begin_[static_cast<size_t>(e)];
           l < link_begin_[static_cast<size_t>(e) + 1]; ++l)
        sum += static_cast<double>(links_[l].form_factor) *
               mesh_.exitance()[static_cast<size_t>(links_[l].source)];
    h.push_back(sum);
  }
  return h;
}

EnergyBalance HierarchicalRadiosity::energy_balance() const {
  EnergyBalance e;
  Color leaving(0.0), delivered(0.0);
  for (int leaf : mesh_.leaves()) {
    const size_t i = static_cast<size_t>(leaf);
    const double a = mesh_.element(leaf).area;
    const Color h_direct_leaf = H_direct_[i];
    e.input += a * (mesh_.exitance()[i] + h_direct_leaf);
    e.absorbed += a * (Color(1.0) - mesh_.reflectance()[i]) * H_leaf_[i];
    leaving += a * B_[i];
  }
  // What the links deliver: per leaf, its (scaled) share of its own and its ancestors' links.
  for (int leaf : mesh_.leaves()) {
    Color h(0.0);
    for (int e = leaf; e >= 0; e = mesh_.element(e).parent)
      for (size_t l = link_begin_[static_cast<size_t>(e)];
           l < link_begin_[static_cast<size_t>(e) + 1]; ++l)
        h += static_cast<double>(links_[l].form_factor) * B_[static_cast<size_t>(links_[l].source)];
    delivered += mesh_.element(leaf).area * leaf_scale_[static_cast<size_t>(leaf)] * h;
  }
  e.escaped = glm::max(Color(0.0), leaving - delivered);
  return e;
}

}  // namespace candela
