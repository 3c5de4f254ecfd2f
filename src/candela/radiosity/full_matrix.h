// The full form-factor matrix of the patches (the leaves of the mesh): F[i][k] = F_ik, the
// fraction of the power leaving patch i that arrives at patch k (Cohen & Wallace 1993 eq. 2.5),
// by one of three methods. float storage: 4 N^2 bytes, 400 MB at 10^4 patches, 40 GB at 10^5 --
// which is why hierarchical radiosity is the default beyond a few thousand patches.
#pragma once

#include <atomic>
#include <cstdint>
#include <vector>

#include "candela/geometry/accel.h"
#include "candela/radiosity/patch_mesh.h"

namespace candela {

enum class FormFactorMethod { kHemicube, kRaycast, kAnalytic };

struct FormFactorOptions {
  FormFactorMethod method = FormFactorMethod::kHemicube;
  int hemicube_res = 64;
  int hemicube_points = 1;  // hemicubes per patch: 1 at its centre, else an n x n Gauss rule
  int raycast_samples = 1;  // n x n points on the source patch and n x n strata of the target
  int analytic_order = 4;   // n x n Gauss points over the source patch
  uint64_t seed = 0;
  // Hemicube with hemicube_points 1: per leaf, where to place it (empty: the centroid), e.g.
  // the centre of the patch's uncovered part (indirect_field.h, leaf_coverage).
  std::vector<Vec3> hemicube_at;
};

struct FormFactorMatrix {
  int n = 0;
  std::vector<float> f;  // row-major, f[i n + k] = F_ik
  uint64_t rays = 0;
  uint64_t evaluations = 0;  // form factors computed (pairs, or hemicube rows x n)
  double seconds = 0.0;

  float at(int i, int k) const { return f[static_cast<size_t>(i) * n + k]; }
  double row_sum(int i) const;
  size_t bytes() const { return f.size() * sizeof(float); }
};

// Bytes the matrix of n patches needs.
inline double full_matrix_bytes(int n) {
  return 4.0 * static_cast<double>(n) * n;
}

// `accel` is built on mesh.patch_scene(). Stops early (rows left 0) if *cancel becomes true.
FormFactorMatrix compute_form_factor_matrix(const PatchMesh& mesh, const Accel& accel,
                                            const FormFactorOptions& options,
                                            const std::atomic<bool>* cancel = nullptr);

// The points and weights at which hemicubes are placed on element e (weights sum to 1).
std::vector<std::pair<Vec3, double>> hemicube_placements(const Element& e, int points);

}  // namespace candela
