// The `ply` and `gltf` shapes of DESIGN.md section 6 (docs/IMPORT.md). Private to
// scene/: called by read_shapes (scene_json_shapes.cpp).
#pragma once

#include <optional>

#include "candela/scene/json_reader.h"
#include "candela/scene/scene.h"
#include "candela/scene/transform.h"

namespace candela::scene_json {

// {"type": "ply", "file": F, ...}: the mesh of F (resolved against the scene's folder) from the
// importer's MeshTable when F is one of its keys, else read from the disk (importers/
// ply_reader.h); indices checked, normals made unit (dropped with a warning when one is zero),
// faces with zero area NOT yet dropped (read_shapes does that as for every mesh). Material 0,
// no transform applied. Errors name the file and the JSON pointer of "file".
TriangleMeshShape read_ply_shape(const Node& shape);

// {"type": "gltf", "file": F, "material"?, "transform"?}: appends one triangle-mesh Shape per
// mesh primitive of F's default scene (each node's global transform, then `transform`), its
// materials named "<stem>/<name>" (one the scene already has under that name is used instead)
// unless `material` overrides them all, its textures, and its KHR_lights_punctual lights. The
// first camera is offered to context().gltf_camera. Notes become warnings.
void read_gltf_shape(const Node& shape, const std::optional<Transform>& transform,
                     std::optional<int> material, Scene& scene);

}  // namespace candela::scene_json
