// Tungsten "mesh" primitives (src/core/primitives/TriangleMesh.cpp) -> candela `ply` shapes whose
// meshes are held in ImportedScene::meshes, or `obj` shapes for .obj files.
#pragma once

#include "candela/scene/importers/tungsten/tungsten_context.h"
#include "candela/scene/importers/tungsten/wo3_reader.h"

namespace candela::tungsten {

// `transform` is the full object-to-world matrix (context.world included).
void convert_mesh(const Node& primitive, const Mat4& transform, Context& context);

// Tungsten's TriangleMesh::calcSmoothVertexNormals: area-weighted vertex normals that are
// split where adjacent faces differ by more than 0.15 pi (27 degrees); splitting adds vertices.
void recompute_smooth_normals(Wo3Mesh& mesh);

}  // namespace candela::tungsten
