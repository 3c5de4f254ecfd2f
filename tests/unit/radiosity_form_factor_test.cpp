// Form factors of src/candela/radiosity/ against ../shared/verify/FORMULAS.md section 3: the
// analytic polygon formula (the oracle), the hemicube (within its documented discretisation
// bound, hemicube.h) and ray casting (within 5 standard errors), and against each other.
#include <gtest/gtest.h>

#include <cmath>

#include "candela/radiosity/full_matrix.h"
#include "candela/radiosity/hemicube.h"
#include "candela/radiosity/polygon_form_factor.h"
#include "candela/radiosity/raycast_form_factor.h"
#include "radiosity_test_util.h"

namespace candela {
namespace {

using test::Quad;

// S&H C-11 and C-14 (FORMULAS.md section 3).
double parallel_rectangles(double a, double b, double c) {
  const double X = a / c, Y = b / c;
  const double sx = std::sqrt(1 + X * X), sy = std::sqrt(1 + Y * Y);
  return 2.0 / (kPi * X * Y) *
         (std::log(std::sqrt((1 + X * X) * (1 + Y * Y) / (1 + X * X + Y * Y))) +
          X * sy * std::atan(X / sy) + Y * sx * std::atan(Y / sx) - X * std::atan(X) -
          Y * std::atan(Y));
}
double perpendicular_rectangles(double l, double w, double h) {
  const double H = h / l, W = w / l, HW = H * H + W * W, s = std::sqrt(HW);
  const double a = (1 + W * W) * (1 + H * H) / (1 + HW);
  const double b = std::pow(W * W * (1 + HW) / ((1 + W * W) * HW), W * W);
  const double c = std::pow(H * H * (1 + HW) / ((1 + H * H) * HW), H * H);
  return (W * std::atan(1 / W) + H * std::atan(1 / H) - s * std::atan(1 / s) +
          0.25 * std::log(a * b * c)) /
         (kPi * W);
}

TEST(RadiosityClosedForms, TheReferenceFormulasGiveTheTabulatedValues) {
  EXPECT_NEAR(parallel_rectangles(1, 1, 1), 0.199825, 1e-6);
  EXPECT_NEAR(parallel_rectangles(2, 1, 1), 0.285875, 1e-6);
  EXPECT_NEAR(parallel_rectangles(1, 1, 2), 0.0685896, 1e-7);
  EXPECT_NEAR(perpendicular_rectangles(1, 1, 1), 0.200044, 1e-6);
  EXPECT_NEAR(perpendicular_rectangles(1, 1, 2), 0.232853, 1e-6);
  EXPECT_NEAR(perpendicular_rectangles(1, 2, 1), 0.116426, 1e-6);
}

// --- Parallel coaxial rectangles a x b at distance c (j below, facing up; k above, facing down)
// and perpendicular ones sharing an edge of length l (j the floor of width w, k the wall of
// height h), each one patch.
std::string two_quads(const Quad& j, const Quad& k) {
  return test::scene_json(R"("m": {"type": "diffuse", "albedo": [0.5, 0.5, 0.5]})",
                          test::quad_json(j, "m") + ", " + test::quad_json(k, "m"));
}
test::MeshedScene parallel_pair(double a, double b, double c) {
  const Quad j{Vec3(0, 0, 0), Vec3(0, 0, b), Vec3(a, 0, b), Vec3(a, 0, 0)};
  const Quad k{Vec3(0, c, 0), Vec3(a, c, 0), Vec3(a, c, b), Vec3(0, c, b)};
  return test::mesh_scene(two_quads(j, k), {1e9, 1, 16});
}
test::MeshedScene perpendicular_pair(double l, double w, double h) {
  // Shared edge along z at x = y = 0; floor (x in [0, w]) faces +y, wall (y in [0, h]) faces +x.
  const Quad j{Vec3(0, 0, 0), Vec3(0, 0, l), Vec3(w, 0, l), Vec3(w, 0, 0)};
  const Quad k{Vec3(0, 0, 0), Vec3(0, h, 0), Vec3(0, h, l), Vec3(0, 0, l)};
  return test::mesh_scene(two_quads(j, k), {1e9, 1, 16});
}

TEST(RadiosityAnalytic, PointToPolygonMatchesTheClosedForms) {
  const Vec3 up(0, 0, 1);
  // dA below the centre of a square of side s at height 1: 4 x corner(s/2).
  for (const auto& [s, f] : {std::pair{1.0, 0.239456}, std::pair{2.0, 0.554126}}) {
    const Vec3 poly[] = {
        {-s / 2, -s / 2, 1}, {s / 2, -s / 2, 1}, {s / 2, s / 2, 1}, {-s / 2, s / 2, 1}};
    EXPECT_NEAR(point_polygon_form_factor(Vec3(0.0), up, poly), f, 1e-6) << s;
  }
  const Vec3 corner[] = {{0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  EXPECT_NEAR(point_polygon_form_factor(Vec3(0.0), up, corner), 0.138532, 1e-6);
  // dA to a coaxial disk R^2/(h^2 + R^2), via a regular 512-gon, which lies between the disks
  // of its inradius R cos(pi/N) and its circumradius R.
  const int n = 512;
  for (const auto& [r, h, f] :
       {std::tuple{1.0, 1.0, 0.5}, std::tuple{0.5, 2.0, 0.0588235}, std::tuple{2.0, 1.0, 0.8}}) {
    std::vector<Vec3> poly;
    for (int i = 0; i < n; ++i)
      poly.push_back(Vec3(r * std::cos(2 * kPi * i / n), r * std::sin(2 * kPi * i / n), h));
    const double fp = point_polygon_form_factor(Vec3(0.0), up, poly);
    const double ri = r * std::cos(kPi / n);
    EXPECT_NEAR(r * r / (h * h + r * r), f, 1e-6);
    EXPECT_LE(fp, f + 1e-12);
    EXPECT_GE(fp, ri * ri / (h * h + ri * ri) - 1e-12);
  }
  // Clipping: a square straddling the tangent plane counts only its upper half.
  const Vec3 tilted[] = {{-1, 1, -1}, {1, 1, -1}, {1, 1, 1}, {-1, 1, 1}};
  const Vec3 upper[] = {{-1, 1, 0}, {1, 1, 0}, {1, 1, 1}, {-1, 1, 1}};
  EXPECT_NEAR(point_polygon_form_factor(Vec3(0.0), up, tilted),
              point_polygon_form_factor(Vec3(0.0), up, upper), 1e-15);
}

TEST(RadiosityAnalytic, AreaToAreaMatchesTheClosedForms) {
  struct Case {
    bool parallel;
    double a, b, c, expected;
  };
  const Case cases[] = {{true, 1, 1, 1, 0.199825},  {true, 2, 1, 1, 0.285875},
                        {true, 1, 1, 2, 0.0685896}, {false, 1, 1, 1, 0.200044},
                        {false, 1, 1, 2, 0.232853}, {false, 1, 2, 1, 0.116426}};
  for (const Case& c : cases) {
    const test::MeshedScene m =
        c.parallel ? parallel_pair(c.a, c.b, c.c) : perpendicular_pair(c.a, c.b, c.c);
    const Element& j = m.leaf_facing(Vec3(0, 1, 0));
    const Element& k = m.leaf_facing(c.parallel ? Vec3(0, -1, 0) : Vec3(1, 0, 0));
    const double exact =
        c.parallel ? parallel_rectangles(c.a, c.b, c.c) : perpendicular_rectangles(c.a, c.b, c.c);
    EXPECT_NEAR(exact, c.expected, 1e-6);
    // Parallel: the point form factor is smooth over j (Gauss converges geometrically);
    // perpendicular: it has a log singularity in its derivative at the shared edge.
    EXPECT_NEAR(analytic_form_factor(j, k, 8), exact, (c.parallel ? 1e-7 : 5e-4) * exact);
    EXPECT_NEAR(analytic_form_factor(j, k, 32), exact, (c.parallel ? 1e-9 : 2e-5) * exact);
    // Reciprocity A_j F_jk = A_k F_kj.
    EXPECT_NEAR(j.area * analytic_form_factor(j, k, 32), k.area * analytic_form_factor(k, j, 32),
                3e-5 * j.area * exact);
  }
}

// --- The hemicube.
TEST(RadiosityHemicube, DeltaFormFactorsMatchFormulas) {
  const struct {
    int n;
    double top, side;
  } sums[] = {{64, 0.554162, 0.111493}, {100, 0.554141, 0.111478}, {256, 0.554129, 0.111470}};
  for (const auto& s : sums) {
    const Hemicube h(s.n);
    EXPECT_NEAR(h.raw_top_sum(), s.top, 1e-6) << s.n;
    EXPECT_NEAR(h.raw_side_sum(), s.side, 1e-6) << s.n;
    EXPECT_NEAR(h.raw_top_sum() + 4 * h.raw_side_sum(), 1.0, 2e-4) << s.n;
    double total = 0.0;
    for (int c = 0; c < h.cell_count(); ++c) total += h.delta(c);
    EXPECT_NEAR(total, 1.0, 1e-12);
  }
  // Cells at N = 100 (dA = 4e-4): top (0.99, 0.99), side (x, z) = (0.01, 0.01), (0.01, 0.99).
  const Hemicube h(100);
  int found = 0;
  for (int c = 0; c < h.cell_count(); ++c) {
    const Vec3 p = h.cell_point(c);
    const auto at = [&](double x, double y, double z) {
      return std::abs(p.x - x) < 1e-9 && std::abs(p.y - y) < 1e-9 && std::abs(p.z - z) < 1e-9;
    };
    if (at(0.99, 0.99, 1)) {
      EXPECT_NEAR(h.raw_delta(c), 1.45301e-5, 1e-10);
      ++found;
    }
    if (at(1, 0.01, 0.01)) {
      EXPECT_NEAR(h.raw_delta(c), 1.27273e-6, 1e-11);
      ++found;
    }
    if (at(1, 0.01, 0.99)) {
      EXPECT_NEAR(h.raw_delta(c), 3.21460e-5, 1e-10);
      ++found;
    }
  }
  EXPECT_EQ(found, 3);
}

// Hemicube F from point x (normal n) to leaf k, with its bound.
std::pair<double, double> hemicube_point(const test::MeshedScene& m, const Hemicube& h,
                                         const Vec3& x, const Vec3& n, int leaf) {
  std::vector<double> row(static_cast<size_t>(m.mesh->leaf_count())), bound(row.size());
  h.accumulate(*m.accel, *m.mesh, x, n, 1.0, row, bound);
  return {row[static_cast<size_t>(leaf)], bound[static_cast<size_t>(leaf)]};
}

TEST(RadiosityHemicube, PointToSquareAndDiskWithinTheDiscretisationBound) {
  const Hemicube h(256);
  // dA at the origin below a centred unit square at height 1: 0.239456.
  const test::MeshedScene sq = parallel_pair(1, 1, 1);
  const Element& k = sq.leaf_facing(Vec3(0, -1, 0));
  const auto [f, bound] = hemicube_point(sq, h, Vec3(0.5, 0, 0.5), Vec3(0, 1, 0), k.leaf);
  std::printf("hemicube 256, dA -> square: %.7f (exact 0.239456), bound %.3g\n", f, bound);
  EXPECT_NEAR(f, 0.239456, bound + 1e-6);
  EXPECT_LT(bound, 0.05 * 0.239456);
  // dA to a coaxial disk R = 1 at h = 1 (0.5), a fan of 256 triangles, one patch each: the sum
  // over them lies between the inradius and circumradius disks, up to the bound.
  const int n = 256;
  std::string positions = "[0, 1, 0]", indices;
  for (int i = 0; i < n; ++i) {
    positions += fmt::format(", [{}, 1, {}]", std::cos(2 * kPi * i / n), std::sin(2 * kPi * i / n));
    indices += fmt::format("{}[0, {}, {}]", i ? ", " : "", 1 + i, 1 + (i + 1) % n);
  }
  const std::string fan =
      fmt::format(R"({{"type": "mesh", "positions": [{}], "indices": [{}], "material": "m"}})",
                  positions, indices);
  // (A floor below it, so that its lower side can receive light and is meshed.)
  const test::Quad floor{Vec3(-2, 0, -2), Vec3(-2, 0, 2), Vec3(2, 0, 2), Vec3(2, 0, -2)};
  const test::MeshedScene disk =
      test::mesh_scene(test::scene_json(R"("m": {"type": "diffuse", "albedo": [0.5, 0.5, 0.5]})",
                                        fan + ", " + test::quad_json(floor, "m")),
                       {1e9, 1, 16});
  // The disk is the union of the fan's patches: its outline cells are those where "sees the
  // disk" changes between 4-neighbours; the polygon is nearly a circle (no sharp corners), so
  // half their dF bounds the error, plus a little for the circle's curvature within a cell.
  std::vector<int> items;
  h.item_buffer(*disk.accel, *disk.mesh, Vec3(0.0), Vec3(0, 1, 0), items);
  const auto on_disk = [&](int c) {
    const int leaf = items[static_cast<size_t>(c)];
    return leaf >= 0 && disk.mesh->element(disk.mesh->leaves()[leaf]).normal.y < -0.5;
  };
  double total = 0.0, total_bound = 8.0 * h.max_delta();
  for (int c = 0; c < h.cell_count(); ++c) {
    if (on_disk(c)) total += h.delta(c);
    for (int k : h.neighbours(c))
      if (k >= 0 && on_disk(k) != on_disk(c)) {
        total_bound += 0.5 * h.delta(c);
        break;
      }
  }
  const double ri = std::cos(kPi / n);
  std::printf("hemicube 256, dA -> disk: %.7f (disk 0.5, inscribed %.7f), bound %.3g\n", total,
              ri * ri / (1 + ri * ri), total_bound);
  EXPECT_GE(total, ri * ri / (1 + ri * ri) - total_bound);
  EXPECT_LE(total, 0.5 + total_bound);
}

// Area-to-area by hemicubes at the n x n Gauss points of j, against the analytic oracle at the
// same points (the bound covers the cells) and the closed form (plus the quadrature error).
TEST(RadiosityHemicube, AreaToAreaWithinTheDiscretisationBound) {
  const Hemicube h(256);
  for (const bool parallel : {true, false}) {
    const test::MeshedScene m = parallel ? parallel_pair(1, 1, 1) : perpendicular_pair(1, 1, 1);
    const Element& j = m.leaf_facing(Vec3(0, 1, 0));
    const Element& k = m.leaf_facing(parallel ? Vec3(0, -1, 0) : Vec3(1, 0, 0));
    const double exact = parallel ? 0.199825 : 0.200044;
    std::vector<double> row(static_cast<size_t>(m.mesh->leaf_count())), bound(row.size());
    double oracle = 0.0;
    for (const auto& [x, w] : hemicube_placements(j, 8)) {
      h.accumulate(*m.accel, *m.mesh, x, j.normal, w, row, bound);
      oracle += w * element_point_form_factor(x, j.normal, k);
    }
    const double f = row[static_cast<size_t>(k.leaf)], b = bound[static_cast<size_t>(k.leaf)];
    std::printf("hemicube 256 x 8x8 points, %s: %.7f (exact %.6f, oracle %.7f), bound %.3g\n",
                parallel ? "parallel" : "perpendicular", f, exact, oracle, b);
    EXPECT_NEAR(f, oracle, b);
    EXPECT_NEAR(f, exact, b + std::abs(oracle - exact) + 1e-6);
    EXPECT_LT(std::abs(oracle - exact), 2e-3 * exact);
    EXPECT_LT(b, 0.1 * exact);
  }
}

// --- Ray casting: unbiased, so within 5 standard errors; the error must be small enough to
// mean something.
TEST(RadiosityRaycast, AreaToAreaWithinStatisticalError) {
  struct Case {
    bool parallel;
    double a, b, c, exact;
  };
  for (const Case& c : {Case{true, 1, 1, 1, 0.199825}, Case{false, 1, 1, 1, 0.200044},
                        Case{false, 1, 2, 1, 0.116426}, Case{false, 1, 1, 2, 0.232853}}) {
    const test::MeshedScene m =
        c.parallel ? parallel_pair(c.a, c.b, c.c) : perpendicular_pair(c.a, c.b, c.c);
    const Element& j = m.leaf_facing(Vec3(0, 1, 0));
    const Element& k = m.leaf_facing(c.parallel ? Vec3(0, -1, 0) : Vec3(1, 0, 0));
    const FormFactorEstimate e = raycast_form_factor(*m.accel, j, k, 48, 4, 17, 1017);
    std::printf("raycast 48x48 / 4x4: %.6f +- %.2g (exact %.6f)\n", e.value, e.standard_error,
                c.exact);
    EXPECT_NEAR(e.value, c.exact, 5.0 * e.standard_error);
    EXPECT_LT(e.standard_error, 3e-3 * c.exact);
    EXPECT_GT(e.standard_error, 0.0);
    // Reciprocity, statistically: A_j F_jk = A_k F_kj.
    const FormFactorEstimate r = raycast_form_factor(*m.accel, k, j, 48, 4, 18, 1018);
    EXPECT_NEAR(j.area * e.value, k.area * r.value,
                5.0 * std::hypot(j.area * e.standard_error, k.area * r.standard_error));
  }
}

TEST(RadiosityHemicube, ReciprocityOfUnequalRectangles) {
  // (l, w, h) = (1, 2, 1): F_12 = 0.116426 from the 2 x 1 floor, F_21 = 0.232853 back.
  const test::MeshedScene m = perpendicular_pair(1, 2, 1);
  const Element& j = m.leaf_facing(Vec3(0, 1, 0));
  const Element& k = m.leaf_facing(Vec3(1, 0, 0));
  const Hemicube h(256);
  const auto hemi = [&](const Element& from, const Element& to) {
    std::vector<double> row(static_cast<size_t>(m.mesh->leaf_count())), bound(row.size());
    for (const auto& [x, w] : hemicube_placements(from, 8))
      h.accumulate(*m.accel, *m.mesh, x, from.normal, w, row, bound);
    return std::pair{row[static_cast<size_t>(to.leaf)], bound[static_cast<size_t>(to.leaf)]};
  };
  const auto [f12, b12] = hemi(j, k);
  const auto [f21, b21] = hemi(k, j);
  EXPECT_NEAR(j.area * f12, k.area * f21, j.area * b12 + k.area * b21 + 2e-3 * 0.232853);
  EXPECT_NEAR(f12, 0.116426, b12 + 2e-3 * 0.116426);
  EXPECT_NEAR(f21, 0.232853, b21 + 2e-3 * 0.232853);
}

// --- Rows of a closed box sum to 1 (FORMULAS.md: any closed enclosure).
TEST(RadiosityFormFactorMatrix, RowsOfAClosedBoxSumToOne) {
  std::string shapes;
  for (const Quad& q : test::box_faces_inward(Vec3(0.0), Vec3(1.0)))
    shapes += (shapes.empty() ? "" : ", ") + test::quad_json(q, "m");
  const test::MeshedScene m = test::mesh_scene(
      test::scene_json(R"("m": {"type": "diffuse", "albedo": [0.5, 0.5, 0.5]})", shapes),
      {1.0 / 16, 1, 16});
  ASSERT_EQ(m.mesh->leaf_count(), 96);
  for (FormFactorMethod method :
       {FormFactorMethod::kHemicube, FormFactorMethod::kRaycast, FormFactorMethod::kAnalytic}) {
    FormFactorOptions o;
    o.method = method;
    o.hemicube_res = 64;
    o.raycast_samples = 2;
    const FormFactorMatrix f = compute_form_factor_matrix(*m.mesh, *m.accel, o);
    double worst = 0.0;
    for (int i = 0; i < f.n; ++i) worst = std::max(worst, std::abs(f.row_sum(i) - 1.0));
    // float storage: 96 entries each rounded to 2^-24 relative.
    EXPECT_LT(worst, 1e-6) << static_cast<int>(method);
    // Reciprocity of the analytic matrix (Gauss order 4 per patch).
    if (method == FormFactorMethod::kAnalytic)
      for (int i = 0; i < f.n; ++i)
        for (int k = 0; k < f.n; ++k) {
          const double ai = m.mesh->element(m.mesh->leaves()[i]).area;
          const double ak = m.mesh->element(m.mesh->leaves()[k]).area;
          ASSERT_NEAR(ai * f.at(i, k), ak * f.at(k, i), 2e-3 * ai * std::max(f.at(i, k), 1e-3f))
              << i << " " << k;
        }
  }
}

// --- The hemicube and ray casting agree when something is in the way: a 0.5 x 0.5 blocker
// halfway between the parallel unit squares.
TEST(RadiosityFormFactors, HemicubeAndRaycastAgreeWithAnOccluder) {
  const Quad j{Vec3(0, 0, 0), Vec3(0, 0, 1), Vec3(1, 0, 1), Vec3(1, 0, 0)};
  const Quad k{Vec3(0, 1, 0), Vec3(1, 1, 0), Vec3(1, 1, 1), Vec3(0, 1, 1)};
  const Quad blocker{Vec3(0.25, 0.5, 0.25), Vec3(0.25, 0.5, 0.75), Vec3(0.75, 0.5, 0.75),
                     Vec3(0.75, 0.5, 0.25)};
  const test::MeshedScene m =
      test::mesh_scene(test::scene_json(R"("m": {"type": "diffuse", "albedo": [0.5, 0.5, 0.5]})",
                                        test::quad_json(j, "m") + ", " + test::quad_json(k, "m") +
                                            ", " + test::quad_json(blocker, "m")),
                       {1e9, 1, 16});
  const Element& ej = m.leaf_facing(Vec3(0, 1, 0));
  // The receiving square faces down at y = 1 (the blocker's lower side faces down too, at 0.5).
  const Element* ek = nullptr;
  for (int e : m.mesh->leaves())
    if (m.mesh->element(e).normal.y < -0.9 && m.mesh->element(e).centroid.y > 0.9)
      ek = &m.mesh->element(e);
  ASSERT_NE(ek, nullptr);
  const Hemicube h(256);
  std::vector<double> row(static_cast<size_t>(m.mesh->leaf_count())), bound(row.size());
  for (const auto& [x, w] : hemicube_placements(ej, 8))
    h.accumulate(*m.accel, *m.mesh, x, ej.normal, w, row, bound);
  const FormFactorEstimate rc = raycast_form_factor(*m.accel, ej, *ek, 24, 8, 5, 1005);
  const double fh = row[static_cast<size_t>(ek->leaf)], bh = bound[static_cast<size_t>(ek->leaf)];
  std::printf("occluded: hemicube %.6f (bound %.3g), raycast %.6f +- %.2g, unoccluded 0.199825\n",
              fh, bh, rc.value, rc.standard_error);
  // The 8x8 Gauss rule over j has its own error, now that the integrand has shadow edges:
  // allowed 1 % on top of the hemicube's bound.
  EXPECT_NEAR(fh, rc.value, bh + 5.0 * rc.standard_error + 0.01 * rc.value);
  EXPECT_LT(rc.value, 0.19);
  EXPECT_GT(rc.value, 0.08);
}

}  // namespace
}  // namespace candela
