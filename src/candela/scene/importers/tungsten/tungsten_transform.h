// Tungsten's "transform" values -> a 4x4 matrix (object space -> world space).
#pragma once

#include "candela/scene/importers/tungsten/tungsten_context.h"

namespace candela::tungsten {

// `node` is a "transform" value: an array of 16 numbers (row-major), or an object with
// position, look_at, up, x_axis, y_axis, z_axis, scale (number or vec3) and rotation (degrees,
// vec3). The object form follows Tungsten's JsonPtr::get(Mat4f &) (src/core/io/JsonPtr.cpp):
//   1. the axes x, y, z start as the unit axes; look_at gives z = look_at - position, up gives y,
//      x_axis/y_axis/z_axis give them directly; they are made orthonormal by Gram-Schmidt in the
//      order of that function's table, and x is negated if the frame is left-handed;
//   2. each axis is multiplied by its scale component;
//   3. each axis is rotated by Mat4f::rotYXZ(rotation) (src/core/math/Mat4f.cpp), which is
//      Ry(ry) * Rx(rx) * Rz(rz): rotate about z first, then x, then y (right-handed, degrees);
//   4. M = [x y z position] as columns.
// So M = T * R_yxz * B * S, with B the frame of step 1.
Mat4 read_transform(const Node& node, Context& context);

// Mat4f::rotYXZ in double precision: Ry(r.y) * Rx(r.x) * Rz(r.z), degrees.
Mat4 rotation_yxz(const Vec3& degrees);

// The lengths of the columns of the linear part (Tungsten's Mat4f::extractScaleVec).
Vec3 column_lengths(const Mat4& m);

}  // namespace candela::tungsten
