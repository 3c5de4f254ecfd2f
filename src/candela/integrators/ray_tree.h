// The ray tree of one pixel (the seed chapter's Figure 6.7 as a tool): each node is a ray with
// what it hit, the local term there, the weights of its reflected and refracted children and the
// radiance of its subtree, so that subtree sums can be checked by hand.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "candela/integrators/local_shading.h"

namespace candela {

struct RayTreeNode {
  enum class Kind { kPrimary, kReflected, kRefracted };
  Kind kind = Kind::kPrimary;
  int depth = 0;
  Vec3 origin{0.0}, direction{0.0};
  bool hit = false;
  Vec3 point{0.0};
  int shape = -1;
  std::string shape_label;  // e.g. "sphere /shapes/2"
  std::string material;
  bool front_face = true;
  Color weight{1.0};         // product of the k_r, k_t factors from the root to this ray
  Color local{0.0};          // local term at the hit (or the background for a miss)
  Color transmittance{1.0};  // Beer-Lambert attenuation along this ray (inside a dielectric)
  double fog = -1.0;         // OpenGL fog factor f on this ray (-1: the scene has no fog)
  double fresnel = -1.0;     // F at a dielectric (-1 if none)
  bool total_internal_reflection = false;
  Color k_r{0.0}, k_t{0.0};  // weights of the reflected and refracted children
  std::vector<ShadowRayRecord> shadows;
  std::vector<std::unique_ptr<RayTreeNode>> children;
  // transmittance * (local + k_r L_reflected + k_t L_refracted), then fogged
  // (f L + (1 - f) C_f) with fog: the radiance this ray carries.
  Color radiance{0.0};
  std::string pruned;  // why a child was not traced ("max_depth", "min_weight"), if so
};

const char* ray_kind_name(RayTreeNode::Kind kind);

// Human-readable tree, one line per node, indented by depth; lights named from `shader`.
std::string ray_tree_text(const RayTreeNode& root, const LocalShader& shader);
std::string ray_tree_json(const RayTreeNode& root, const LocalShader& shader);

}  // namespace candela
