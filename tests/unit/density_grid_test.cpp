// DensityGrid (pbrt-v4 SampledGrid semantics) and the majorant grid's DDA iterator
// (pbrt-v4 DDAMajorantIterator).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "candela/media/majorant_grid.h"
#include "candela/scene/density_grid.h"

namespace candela {
namespace {

// A grid with value(x, y, z) = f at each sample, over [lo, hi].
template <typename F>
DensityGrid make_grid(int nx, int ny, int nz, Vec3 lo, Vec3 hi, F f) {
  DensityGrid g;
  g.nx = nx, g.ny = ny, g.nz = nz;
  g.lo = lo, g.hi = hi;
  g.values.resize(static_cast<size_t>(nx) * ny * nz);
  for (int z = 0; z < nz; ++z)
    for (int y = 0; y < ny; ++y)
      for (int x = 0; x < nx; ++x) g.values[(z * ny + y) * nx + x] = f(x, y, z);
  return g;
}

DensityGrid random_grid(std::mt19937& rng, int nx, int ny, int nz) {
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  return make_grid(nx, ny, nz, Vec3(-1.0, 0.5, 2.0), Vec3(1.5, 1.0, 4.0),
                   [&](int, int, int) { return u(rng) < 0.3f ? 0.0f : 5.0f * u(rng); });
}

// The centre of sample (x, y, z) in medium space.
Vec3 centre(const DensityGrid& g, double x, double y, double z) {
  return g.lo + (g.hi - g.lo) * Vec3((x + 0.5) / g.nx, (y + 0.5) / g.ny, (z + 0.5) / g.nz);
}

TEST(DensityGrid, TrilinearAtKnownPoints) {
  // A linear function of the sample index is reproduced exactly between sample centres.
  auto f = [](int x, int y, int z) { return float(1 + x + 2 * y + 4 * z); };
  const DensityGrid g = make_grid(4, 3, 5, Vec3(0.0), Vec3(2.0, 3.0, 1.0), f);
  EXPECT_DOUBLE_EQ(g.lookup(centre(g, 0, 0, 0)), 1.0);
  EXPECT_DOUBLE_EQ(g.lookup(centre(g, 3, 2, 4)), 1 + 3 + 4 + 16);
  EXPECT_NEAR(g.lookup(centre(g, 1.5, 0.25, 2.75)), 1 + 1.5 + 0.5 + 11.0, 1e-12);
  EXPECT_NEAR(g.lookup(centre(g, 2.2, 1.9, 0.1)), 1 + 2.2 + 3.8 + 0.4, 1e-12);
  // A product term: the trilinear blend of the 8 corners.
  const DensityGrid h = make_grid(2, 2, 2, Vec3(0.0), Vec3(1.0),
                                  [](int x, int y, int z) { return float(x * y * z); });
  EXPECT_NEAR(h.lookup(centre(h, 0.3, 0.6, 0.5)), 0.3 * 0.6 * 0.5, 1e-12);
  EXPECT_DOUBLE_EQ(h.max_value(), 1.0);
}

TEST(DensityGrid, FallsToZeroOverTheBoundaryHalfCellAndIsZeroOutside) {
  const DensityGrid g = make_grid(4, 4, 4, Vec3(0.0), Vec3(1.0), [](int, int, int) { return 2.f; });
  // Between the sample centres: 2; from the last centre (0.875) to the bound the blend with the
  // 0 beyond the lattice: 1.5 a quarter cell out, 1 at the bound; 0 outside.
  EXPECT_DOUBLE_EQ(g.lookup(Vec3(0.5)), 2.0);
  EXPECT_NEAR(g.lookup(Vec3(1.0 - 0.0625, 0.5, 0.5)), 1.5, 1e-12);
  EXPECT_NEAR(g.lookup(Vec3(0.0625, 0.5, 0.5)), 1.5, 1e-12);
  EXPECT_NEAR(g.lookup(Vec3(1.0, 0.5, 0.5)), 1.0, 1e-12);
  EXPECT_NEAR(g.lookup(Vec3(0.5, 0.0, 1.0)), 0.5, 1e-12);
  for (const Vec3& p :
       {Vec3(-0.01, 0.5, 0.5), Vec3(0.5, 1.2, 0.5), Vec3(0.5, 0.5, -3.0), Vec3(2.0), Vec3(-1.0)})
    EXPECT_EQ(g.lookup(p), 0.0) << p.x << " " << p.y << " " << p.z;
  EXPECT_EQ(DensityGrid{}.lookup(Vec3(0.5)), 0.0);
  EXPECT_EQ(DensityGrid{}.max_in_box(Vec3(0.0), Vec3(1.0)), 0.0);
}

TEST(DensityGrid, MaxInBoxBoundsLookupAndIsTightForOneSample) {
  std::mt19937 rng(15);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const DensityGrid g = random_grid(rng, 7, 5, 6);
  const Vec3 ext = g.hi - g.lo;
  for (int box = 0; box < 300; ++box) {
    // Boxes from a fraction of a cell to larger than the grid, partly outside.
    const double size = std::pow(10.0, -2.0 + 2.5 * u(rng));
    const Vec3 a = g.lo - 0.2 * ext + 1.4 * ext * Vec3(u(rng), u(rng), u(rng));
    const Vec3 b = a + size * ext * Vec3(u(rng), u(rng), u(rng));
    const double m = g.max_in_box(a, b);
    for (int i = 0; i < 50; ++i) {
      const Vec3 p = a + (b - a) * Vec3(u(rng), u(rng), u(rng));
      ASSERT_LE(g.lookup(p), m * (1 + 1e-12)) << "box " << box;
    }
    for (const Vec3& p : {a, b}) ASSERT_LE(g.lookup(p), m * (1 + 1e-12));
  }
  // One non-zero sample: the box around its centre sees exactly its value; a box that ends
  // where its support begins sees 0.
  const DensityGrid one = make_grid(5, 5, 5, Vec3(0.0), Vec3(1.0), [](int x, int y, int z) {
    return x == 2 && y == 3 && z == 1 ? 3.5f : 0.0f;
  });
  const Vec3 c = centre(one, 2, 3, 1);
  EXPECT_EQ(one.max_in_box(c - 1e-3, c + 1e-3), 3.5);
  EXPECT_EQ(one.lookup(c), 3.5);
  EXPECT_EQ(one.max_in_box(Vec3(0.0), Vec3(centre(one, 1, 5, 5).x, 1.0, 1.0)), 0.0);
  EXPECT_EQ(one.max_in_box(Vec3(0.0), Vec3(1.0, 1.0, centre(one, 0, 0, 0).z)), 0.0);
  EXPECT_EQ(one.max_in_box(Vec3(2.0), Vec3(3.0)), 0.0);
}

TEST(MajorantGrid, BuildHoldsTheMaxOfEachCell) {
  std::mt19937 rng(3);
  const DensityGrid g = random_grid(rng, 20, 9, 33);
  const MajorantGrid m = MajorantGrid::build(g);
  ASSERT_EQ(m.res, (std::array<int, 3>{16, 16, 16}));
  EXPECT_EQ(m.lo, g.lo);
  EXPECT_EQ(m.hi, g.hi);
  float overall = 0.0f;
  for (float v : m.max_density) overall = std::max(overall, v);
  EXPECT_EQ(overall, g.max_value());
}

// Walks the iterator and checks contiguity, coverage of [t_min, t_max] within the bounds, and
// the majorant against lookup() at random points of each segment.
void check_ray(const DensityGrid& g, const MajorantGrid& m, const Vec3& o, const Vec3& d,
               double t_min, double t_max, std::mt19937& rng) {
  // The part of [t_min, t_max] inside [lo, hi], by the slab test.
  double t0 = t_min, t1 = t_max;
  for (int a = 0; a < 3; ++a) {
    if (d[a] == 0.0) {
      if (o[a] < g.lo[a] || o[a] > g.hi[a]) t1 = -1e300;
      continue;
    }
    double ta = (g.lo[a] - o[a]) / d[a], tb = (g.hi[a] - o[a]) / d[a];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta), t1 = std::min(t1, tb);
  }
  MajorantIterator it(m, o, d, t_min, t_max);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int count = 0;
  double last = 0.0;
  while (auto seg = it.next()) {
    if (count == 0)
      EXPECT_NEAR(seg->t0, t0, 1e-12 * (1 + std::abs(t0)));
    else
      EXPECT_EQ(seg->t0, last);
    EXPECT_LE(seg->t0, seg->t1);
    for (int i = 0; i < 8; ++i) {
      const double t = seg->t0 + (seg->t1 - seg->t0) * u(rng);
      EXPECT_LE(g.lookup(o + t * d), seg->max_density * (1 + 1e-9) + 1e-9);
    }
    last = seg->t1;
    ASSERT_LT(++count, 1000);
  }
  if (t0 < t1) {
    ASSERT_GT(count, 0);
    EXPECT_NEAR(last, t1, 1e-12 * (1 + std::abs(t1)));
  } else {
    EXPECT_EQ(count, 0);
  }
}

TEST(MajorantIterator, SegmentsAreContiguousCoverTheBoundsAndBoundTheDensity) {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const DensityGrid g = random_grid(rng, 24, 17, 40);
  const MajorantGrid m = MajorantGrid::build(g);
  const Vec3 ext = g.hi - g.lo;
  for (int ray = 0; ray < 400; ++ray) {
    const Vec3 o = g.lo - 0.5 * ext + 2.0 * ext * Vec3(u(rng), u(rng), u(rng));
    Vec3 d = Vec3(u(rng), u(rng), u(rng)) * 2.0 - 1.0;
    d *= 0.1 + 3.0 * u(rng);  // not unit
    const double t_min = ray % 3 == 0 ? 0.0 : -u(rng);
    const double t_max = ray % 5 == 0 ? 1e30 : 3.0 * u(rng);
    check_ray(g, m, o, d, t_min, t_max, rng);
  }
}

TEST(MajorantIterator, AxisParallelNegativeAndMissingRays) {
  std::mt19937 rng(7);
  const DensityGrid g = random_grid(rng, 10, 10, 10);
  const MajorantGrid m = MajorantGrid::build(g, 4);
  const Vec3 mid = 0.5 * (g.lo + g.hi);
  for (int a = 0; a < 3; ++a)
    for (double s : {1.0, -1.0, 0.5, -2.0}) {
      Vec3 d(0.0);
      d[a] = s;
      const Vec3 o = mid - 10.0 * d + Vec3(1e-3, -2e-3, 3e-3);
      check_ray(g, m, o, d, 0.0, 1e9, rng);
      check_ray(g, m, mid, d, 0.0, 1e9, rng);    // starts inside
      check_ray(g, m, mid, -d, 0.0, 0.01, rng);  // ends inside
      // Along a cell boundary plane and along the bounds' face.
      Vec3 on_face = mid;
      on_face[(a + 1) % 3] = g.lo[(a + 1) % 3];
      check_ray(g, m, on_face - 10.0 * d, d, 0.0, 1e9, rng);
    }
  // Negative zero components step like positive zeros.
  check_ray(g, m, mid - Vec3(5.0, 0.0, 0.0), Vec3(1.0, -0.0, -0.0), 0.0, 1e9, rng);
  // Rays that miss: beside the box, pointing away, or with [t_min, t_max] before the box.
  for (const auto& [o, d, t1] :
       {std::tuple{g.hi + 1.0, Vec3(1.0, 0.0, 0.0), 1e9}, std::tuple{mid, Vec3(0, 0, 1), -1.0},
        std::tuple{g.lo - 1.0, Vec3(-1.0, -1.0, -1.0), 1e9},
        std::tuple{g.lo - 5.0, Vec3(1.0, 1.0, 1.0), 1.0}}) {
    MajorantIterator it(m, o, d, 0.0, t1);
    EXPECT_FALSE(it.next().has_value());
    check_ray(g, m, o, d, 0.0, t1, rng);
  }
}

}  // namespace
}  // namespace candela
