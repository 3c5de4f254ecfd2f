// PhotonMap (photon/photon_map.h): the kd-tree's k nearest neighbours within a radius equal a
// brute-force search on random photons and queries, and radius queries return exactly the photons
// within the radius; the point grid of sppm lists every point whose sphere holds a position.
#include <gtest/gtest.h>

#include <algorithm>

#include "candela/core/parallel.h"
#include "candela/core/rng.h"
#include "candela/photon/photon_map.h"
#include "candela/photon/point_grid.h"

namespace candela {
namespace {

std::vector<Photon> random_photons(size_t n, Pcg32& rng) {
  std::vector<Photon> photons(n);
  for (Photon& p : photons) {
    // Clustered: half uniform in a cube, half on a plane, as photons on surfaces are.
    const float x = static_cast<float>(rng.next_double()),
                y = static_cast<float>(rng.next_double());
    const float z = rng.next_double() < 0.5 ? static_cast<float>(rng.next_double()) : 0.25f;
    p.p = glm::vec3(x, y, z) * 4.0f - 2.0f;
    p.power = glm::vec3(1.0f);
  }
  return photons;
}

TEST(PhotonMap, NearestEqualsBruteForce) {
  Pcg32 rng(7, 1);
  const std::vector<Photon> photons = random_photons(20000, rng);
  const PhotonMap map(photons);
  ASSERT_EQ(map.size(), photons.size());
  std::vector<PhotonNeighbor> tree, brute;
  int compared = 0;
  for (int q = 0; q < 500; ++q) {
    const Vec3 p(rng.next_double() * 4.4 - 2.2, rng.next_double() * 4.4 - 2.2,
                 q % 2 ? -1.0 : rng.next_double() * 4.4 - 2.2);
    const int k = 1 + static_cast<int>(rng.next_u32() % 200);
    const double r = q % 3 == 0 ? 10.0 : 0.05 + 0.5 * rng.next_double();
    map.nearest(p, k, r, &tree);
    nearest_brute_force(map.photons(), p, k, r, &brute);
    ASSERT_EQ(tree.size(), brute.size()) << "query " << q;
    for (size_t i = 0; i < tree.size(); ++i) {
      // Both lists are sorted by (distance, index): random float positions do not tie.
      EXPECT_EQ(tree[i].d2, brute[i].d2) << "query " << q << " rank " << i;
      EXPECT_EQ(tree[i].index, brute[i].index) << "query " << q << " rank " << i;
      ++compared;
    }
  }
  EXPECT_GT(compared, 10000);
}

// The map keeps its photons in the kd-tree's order: a permutation of the input that does not
// depend on the number of threads building the tree.
TEST(PhotonMap, TreeOrderIsAPermutationIndependentOfThreads) {
  Pcg32 rng(9, 1);
  std::vector<Photon> photons = random_photons(100000, rng);
  for (size_t i = 0; i < photons.size(); ++i) photons[i].state = static_cast<int32_t>(i);
  std::vector<int32_t> one, two;
  {
    ThreadLimit limit(1);
    const PhotonMap map(photons);
    for (const Photon& p : map.photons()) one.push_back(p.state);
  }
  {
    ThreadLimit limit(2);
    const PhotonMap map(photons);
    for (const Photon& p : map.photons()) two.push_back(p.state);
  }
  EXPECT_EQ(one, two);
  std::vector<int32_t> sorted = one;
  std::sort(sorted.begin(), sorted.end());
  for (size_t i = 0; i < sorted.size(); ++i) ASSERT_EQ(sorted[i], static_cast<int32_t>(i));
}

TEST(PhotonMap, WithinReturnsExactlyThePhotonsInTheRadius) {
  Pcg32 rng(8, 1);
  const std::vector<Photon> photons = random_photons(5000, rng);
  const PhotonMap map(photons);
  std::vector<PhotonNeighbor> found, brute;
  for (int q = 0; q < 200; ++q) {
    const Vec3 p(rng.next_double() * 4 - 2, rng.next_double() * 4 - 2, rng.next_double() * 4 - 2);
    const double r = 0.05 + 0.6 * rng.next_double();
    map.within(p, r, &found);
    nearest_brute_force(map.photons(), p, static_cast<int>(photons.size()), r, &brute);
    std::vector<uint32_t> a, b;
    for (const auto& n : found) a.push_back(n.index);
    for (const auto& n : brute) b.push_back(n.index);
    std::sort(a.begin(), a.end());
    std::sort(b.begin(), b.end());
    EXPECT_EQ(a, b) << "query " << q;
  }
}

TEST(PhotonMap, EmptyMapFindsNothingAndMovesKeepTheTree) {
  PhotonMap empty;
  std::vector<PhotonNeighbor> out{{1, 1.0f}};
  empty.nearest(Vec3(0.0), 5, 1.0, &out);
  EXPECT_TRUE(out.empty());
  Pcg32 rng(9, 1);
  PhotonMap a(random_photons(1000, rng));
  PhotonMap b = std::move(a);  // the tree points at the photons' buffer, which moves along
  b.nearest(Vec3(0.0), 10, 5.0, &out);
  std::vector<PhotonNeighbor> brute;
  nearest_brute_force(b.photons(), Vec3(0.0), 10, 5.0, &brute);
  ASSERT_EQ(out.size(), 10u);
  for (size_t i = 0; i < out.size(); ++i) EXPECT_EQ(out[i].d2, brute[i].d2);
}

TEST(PointGrid, ListsEveryPointWhoseSphereHoldsTheQuery) {
  Pcg32 rng(10, 1);
  std::vector<Vec3> centers(3000);
  std::vector<double> radii(3000);
  for (size_t i = 0; i < centers.size(); ++i) {
    centers[i] = Vec3(rng.next_double(), rng.next_double(), rng.next_double()) * 3.0;
    radii[i] = i % 10 == 0 ? 0.0 : 0.02 + 0.1 * rng.next_double();
  }
  const PointGrid grid(centers, radii);
  int inside = 0;
  for (int q = 0; q < 3000; ++q) {
    const Vec3 p = Vec3(rng.next_double(), rng.next_double(), rng.next_double()) * 3.0;
    const auto c = grid.candidates(p);
    for (size_t i = 0; i < centers.size(); ++i) {
      const bool holds = radii[i] > 0.0 && glm::length(centers[i] - p) < radii[i];
      if (!holds) continue;
      ++inside;
      EXPECT_NE(std::find(c.begin(), c.end(), static_cast<uint32_t>(i)), c.end())
          << "point " << i << " query " << q;
    }
  }
  EXPECT_GT(inside, 300);  // about 0.14 spheres hold a random query point
}

}  // namespace
}  // namespace candela
