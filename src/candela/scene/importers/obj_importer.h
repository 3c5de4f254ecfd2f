// Wavefront OBJ meshes with their MTL materials (read with tinyobjloader 2.0).
//
// Every group ("g") and object ("o") of the file goes into the one mesh; negative (relative)
// indices are resolved by tinyobjloader. Faces with more than 3 vertices are triangulated by ear
// clipping (scene/triangulate.h) in their best-fit plane, keeping the OBJ's counter-clockwise
// front side. Faces that have zero area or are not simple are left out and counted. Vertex
// normals and texture coordinates are kept when every face vertex has one; otherwise the mesh is
// flat-shaded and/or has no uvs (with a warning). Smoothing groups ("s N"): a face of a group
// N > 0 without "vn" gets area-weighted vertex normals averaged over its group; "s off" faces
// keep their face normal (docs/SCENE_FORMAT.md, "obj").
//
// MTL materials map to candela materials as DESIGN.md section 2 says (MTL is the Phong model):
//   Ka -> phong.ambient, Kd -> phong.diffuse, Ks -> phong.specular, Ns -> phong.shininess,
//   Ke -> emission (map_Ke: times the texture's mean, with a warning: emission is untextured);
//   illum 3..7 ("reflection: ray trace on" in the MTL specification) -> phong.reflect = Ks;
//   illum 4, 6 or 7 with an Ni other than 1 -> dielectric with ior = Ni and tint = Tf (white
//   where Tf is not given); otherwise d (dissolve) < 0.5 -> dielectric with ior Ni (1 where not
//   given) and tint Tf, and 0.5 <= d < 1 -> opaque, each with a warning (candela has no partial
//   transparency). MTL textures (map_Kd, ...) are not read yet: one warning per file names the
//   materials that have them. Negative colours are clamped to 0. A missing mtllib file is one
//   warning naming it; the faces without a material then get "<stem>/default" (phong defaults).
#pragma once

#include <string>
#include <vector>

#include "candela/scene/scene.h"

namespace candela {

struct ObjMesh {
  // face_materials[i] indexes `materials`, or is -1 where the face has no MTL material.
  TriangleMeshShape mesh;
  // One per MTL material of the file, named "<obj file stem>/<mtl name>".
  std::vector<Material> materials;
  int dropped_faces = 0;  // faces left out: zero area or not simple
};

// Loads `path`. Throws InputError("<path>: <what>") if the file cannot be read or parsed.
ObjMesh load_obj(const std::string& path);

}  // namespace candela
