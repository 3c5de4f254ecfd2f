// read_vdb_density: OpenVDB's io::File API (openvdb.org, "OpenVDB Cookbook": reading grids,
// evalActiveVoxelBoundingBox, ValueAccessor).
#include "candela/scene/vdb_file.h"

#include <fmt/format.h>

#include <openvdb/openvdb.h>
#include <cmath>
#include <filesystem>
#include <mutex>
#include <vector>

#include "candela/core/error.h"

namespace candela {
namespace {

// More voxels than this (1 GiB of floats) is almost certainly a mistake.
constexpr long long kMaxVoxels = 1LL << 28;

[[noreturn]] void fail(const std::string& file, const std::string& what) {
  throw InputError(fmt::format("{}: {}", file, what));
}

// The index-to-world map as scale and translation: world = scale * index + offset per axis.
void axis_aligned_map(const std::string& file, const openvdb::math::Transform& transform,
                      openvdb::Vec3d& scale, openvdb::Vec3d& offset) {
  if (!transform.isLinear())
    fail(file, "the grid's transform is not linear (only scale and translation are supported)");
  const openvdb::Mat4d m = transform.baseMap()->getAffineMap()->getMat4();
  // OpenVDB's matrices act on row vectors: world = index * M, translation in row 3.
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (i != j && m(i, j) != 0.0)
        fail(file,
             "the grid's transform rotates or shears (only axis-aligned scale and "
             "translation are supported)");
  for (int i = 0; i < 3; ++i) {
    scale[i] = m(i, i);
    offset[i] = m(3, i);
    if (!(scale[i] > 0.0) || !std::isfinite(scale[i]) || !std::isfinite(offset[i]))
      fail(file, fmt::format("the grid's transform has a non-positive or non-finite scale {} on "
                             "axis {}",
                             scale[i], "xyz"[i]));
  }
}

}  // namespace

DensityGrid read_vdb_density(const std::string& file, const std::string& grid_name) {
  static std::once_flag once;
  std::call_once(once, [] { openvdb::initialize(); });

  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) fail(file, "OpenVDB file not found");

  openvdb::GridBase::Ptr base;
  std::vector<std::string> names;
  try {
    openvdb::io::File vdb(file);
    vdb.open(false);  // no delayed loading: the file is read once and closed
    for (auto it = vdb.beginName(); it != vdb.endName(); ++it) names.push_back(it.gridName());
    if (vdb.hasGrid(grid_name)) base = vdb.readGrid(grid_name);
    vdb.close();
  } catch (const openvdb::Exception& e) {
    fail(file, fmt::format("not a readable OpenVDB file ({})", e.what()));
  }
  if (!base) {
    fail(file, fmt::format("no grid named \"{}\"; the file has {}", grid_name,
                           names.empty() ? std::string("no grids")
                                         : fmt::format("\"{}\"", fmt::join(names, "\", \""))));
  }
  const openvdb::FloatGrid::Ptr grid = openvdb::gridPtrCast<openvdb::FloatGrid>(base);
  if (!grid)
    fail(file, fmt::format("grid \"{}\" holds {} values, not float", grid_name, base->valueType()));

  openvdb::Vec3d scale, offset;
  axis_aligned_map(file, grid->transform(), scale, offset);

  const openvdb::CoordBBox box = grid->evalActiveVoxelBoundingBox();
  if (box.empty()) fail(file, fmt::format("grid \"{}\" has no active voxels", grid_name));
  const openvdb::Coord dim = box.dim();
  const long long count = static_cast<long long>(dim.x()) * dim.y() * dim.z();
  if (count > kMaxVoxels)
    fail(file, fmt::format("grid \"{}\": {}x{}x{} voxels is more than the {} supported", grid_name,
                           dim.x(), dim.y(), dim.z(), kMaxVoxels));

  DensityGrid out;
  out.nx = dim.x(), out.ny = dim.y(), out.nz = dim.z();
  out.values.resize(static_cast<size_t>(count));
  const openvdb::Coord lo = box.min();
  auto accessor = grid->getConstAccessor();
  for (int z = 0; z < out.nz; ++z)
    for (int y = 0; y < out.ny; ++y)
      for (int x = 0; x < out.nx; ++x) {
        const openvdb::Coord ijk(lo.x() + x, lo.y() + y, lo.z() + z);
        const float v = accessor.getValue(ijk);
        if (!std::isfinite(v) || v < 0.0f)
          fail(file, fmt::format("grid \"{}\": density {} at voxel ({}, {}, {}) is not a finite "
                                 "value >= 0",
                                 grid_name, v, ijk.x(), ijk.y(), ijk.z()));
        out.values[(static_cast<size_t>(z) * out.ny + y) * out.nx + x] = v;
      }
  // Voxel centres at integer index coordinates: the box spans min - 1/2 .. max + 1/2.
  for (int i = 0; i < 3; ++i) {
    out.lo[i] = scale[i] * (box.min()[i] - 0.5) + offset[i];
    out.hi[i] = scale[i] * (box.max()[i] + 0.5) + offset[i];
  }
  return out;
}

}  // namespace candela
