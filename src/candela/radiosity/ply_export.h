// The solved patches as a PLY file (Turk 1994, "The PLY Polygon File Format"), binary little
// endian: one face per patch (3 or 4 vertices of its own, so patches stay flat), each vertex
// carrying the patch's radiosity as `red green blue` (uchar: the sRGB encoding of the radiance
// B/pi, clamped, as a PNG of the flat display would show it) and as linear floats
// `radiosity_r radiosity_g radiosity_b` (W/m^2).
#pragma once

#include <span>
#include <string>

#include "candela/radiosity/patch_mesh.h"

namespace candela {

// Writes `mesh`'s leaves with their radiosity (one value per leaf). Throws InputError if the
// file cannot be written.
void write_patches_ply(const std::string& path, const PatchMesh& mesh,
                       std::span<const Color> leaf_radiosity);

}  // namespace candela
