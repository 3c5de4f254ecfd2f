// Tungsten primitives (src/core/primitives/*.cpp) -> candela shapes and lights.
#pragma once

#include "candela/scene/importers/tungsten/tungsten_context.h"

namespace candela::tungsten {

// Tungsten's primitive type names (src/core/primitives/PrimitiveFactory.cpp).
const std::vector<std::string>& primitive_type_names();

// Candela's environment image has -z at its centre column and +x at u = 0.75
// (lights/environment.h); Tungsten's infinite_sphere has +x at u = 0.5 and +z at u = 0.75, in
// the frame of its transform's rotation R (InfiniteSphere::directionToUV); both put +y at the
// top row. The two agree after the whole scene is rotated by W = Ry(90 deg) R^-1, so when the
// file has an environment image, this returns that W (and notes it); otherwise identity.
Mat4 world_rotation_for_environment(const Node& primitives, Context& context);

// Appends the candela shapes (document "shapes") or lights ("lights") of one primitive.
void convert_primitive(const Node& primitive, Context& context);

// The emitted radiance of a primitive from "emission" (radiance) or "power" (watts), given its
// area-to-radiance factor: Primitive::prepareForRender scales power by powerToRadianceFactor(),
// which is 1/(pi A) for the area primitives and 1/(4 pi) for point and infinite_sphere.
std::optional<Color> primitive_emission(const Node& primitive, double power_to_radiance);

}  // namespace candela::tungsten
