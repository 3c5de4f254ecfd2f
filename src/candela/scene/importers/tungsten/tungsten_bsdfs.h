// Tungsten BSDFs (src/core/bsdfs/*.cpp) and textures -> candela materials
// (docs/SCENE_FORMAT.md section 5). What cannot be mapped exactly is an import note naming what
// changes; an unknown type is an error listing Tungsten's types.
#pragma once

#include <optional>
#include <string>

#include "candela/scene/importers/tungsten/tungsten_context.h"

namespace candela::tungsten {

// Tungsten's BSDF type names (src/core/bsdfs/BsdfFactory.cpp).
const std::vector<std::string>& bsdf_type_names();

// The candela material (without emission) for the Tungsten BSDF object `bsdf`. Returns nullopt
// for a `forward` BSDF (an invisible, index-matched surface: the caller drops the primitive).
std::optional<Json> convert_bsdf(const Node& bsdf, Context& context);

// A Tungsten texture value (number, [r, g, b], an image file name, or a bitmap / checker /
// constant object) as a candela "colour or texture" (SCENE_FORMAT.md section 5.1).
Json convert_albedo(const Node& value, Context& context);

// The name of the candela material for a primitive's "bsdf" value (a name, an inline object, or
// absent: Tungsten's default Lambert BSDF with albedo 1), with `emission` radiance (front side)
// if given. Writes the material into the document the first time. Returns nullopt if the BSDF
// is `forward`.
std::optional<std::string> material_for(const Node& primitive, const std::optional<Color>& emission,
                                        Context& context);
// The same for a "bsdf" value `ref` (absent: the default) of the primitive at pointer `owner`.
std::optional<std::string> material_for_value(const std::optional<Node>& ref,
                                              const std::string& owner,
                                              const std::optional<Color>& emission,
                                              Context& context);

}  // namespace candela::tungsten
