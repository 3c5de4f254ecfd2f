// The hit record of a primitive that Embree or candela's own structures found, refined in
// double precision (accel.cpp).
#pragma once

#include "candela/geometry/instance_transforms.h"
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

// The hit on primitive `prim` of `shape`, placed by instance `x` (null: an ordinary shape): a
// sphere intersected again exactly, a triangle as refine_triangle_hit. Sets every field but
// the ids and front_face.
void refine_shape_hit(const Ray& ray, const Shape& shape, const InstanceXf* x, unsigned prim,
                      double t_found, double u, double v, Hit& hit);

}  // namespace candela
