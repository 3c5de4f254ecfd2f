// Reading a `grid` medium's density from an OpenVDB file (DESIGN.md section 5, "file" and
// "grid"). OpenVDB's headers stay inside vdb_file.cpp: they are heavy to compile.
#pragma once

#include <string>

#include "candela/scene/density_grid.h"

namespace candela {

// Reads the float grid `grid_name` of the OpenVDB file `file` and densifies the bounding box of
// its active voxels into a DensityGrid (inactive voxels inside the box take the grid's value
// there, the background). OpenVDB puts a voxel's centre at its integer index coordinates, so
// [lo, hi] is the box's index bounds widened by half a voxel, mapped by the grid's index-to-world
// transform: the voxel centres land on the DensityGrid's cell centres. The transform must be
// linear and axis-aligned with positive scales (a scale and a translation); anything else, a
// missing file, a file that is not a VDB, no grid of that name (the message lists the names),
// a grid that does not hold floats, no active voxels, or a value that is negative or not finite
// throws InputError with the file name in the message.
DensityGrid read_vdb_density(const std::string& file, const std::string& grid_name);

}  // namespace candela
