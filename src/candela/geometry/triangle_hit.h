// The hit record of a triangle that Embree found, refined in double precision (accel.cpp).
#pragma once

#include "candela/geometry/ray.h"
#include "candela/scene/scene.h"
#include "candela/scene/transform.h"

namespace candela {

// The hit on triangle `prim` of `mesh`, placed by `x` (nullptr: world space already; `mirror`:
// its determinant is negative). The instanced triangle is refined in world space: its vertices
// and vertex normals transformed in double exactly as transform_mesh transforms a copy (winding
// reversed when mirroring), so that a hit on an instance equals the hit on the copy written out
// as an ordinary shape. (t_embree, u, v): Embree's hit, kept where the exact solve fails.
void refine_triangle_hit(const Ray& ray, const TriangleMeshShape& mesh, unsigned prim,
                         const Transform* x, bool mirror, double t_embree, double u, double v,
                         Hit& hit);

}  // namespace candela
