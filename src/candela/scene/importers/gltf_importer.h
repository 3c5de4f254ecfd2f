// glTF 2.0 files (.gltf with .bin files or data URIs, and .glb), read with tinygltf 2.7 (Debian's
// libtinygltf-dev, built with stb_image): the default scene's node hierarchy, each mesh
// primitive as a triangle mesh, PBR metallic-roughness materials, KHR_lights_punctual lights
// and the first camera (docs/IMPORT.md has the table of what maps how).
//
// glTF's conventions are candela's (glTF 2.0 specification, section 3.4 "Coordinate System and
// Units"): right-handed, +Y up, metres, counter-clockwise front faces; a node whose global
// transform has a negative determinant shows its primitives' other side, which is what
// transform_mesh does (scene/transform.h). Only the texture v axis differs: glTF's uv (0, 0) is
// the upper-left corner of an image (specification section 3.8 "Textures"; Khronos's
// TextureCoordinateTest sample model), candela's the lower-left, so v_candela = 1 - v_gltf.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "candela/scene/scene.h"

namespace candela {

// One mesh primitive and the global transform of the node that holds it.
struct GltfMesh {
  TriangleMeshShape mesh;  // the primitive's own coordinates; material indexes GltfScene::materials
  Mat4 to_world{1.0};      // the node's global transform (invertible, affine)
  std::string name;        // "/meshes/M/primitives/P" (for messages)
};

struct GltfScene {
  std::vector<Material>
      materials;                  // named "<file stem>/<material name>"; textures index `textures`
  std::vector<Texture> textures;  // images index `images`; `file` is a key unique to the image
  std::vector<Image> images;      // linear RGB
  std::vector<GltfMesh> meshes;
  std::vector<Light> lights;         // in the glTF scene's coordinates
  std::optional<CameraDesc> camera;  // the first camera met in the node hierarchy
  std::vector<std::string> notes;    // "<path>: <construct>: <what changes>"
};

// Throws InputError("<path>: <what>") for a file that cannot be read, is not glTF 2.0, or
// whose accessors, indices or node hierarchy are invalid.
GltfScene read_gltf(const std::string& path);

}  // namespace candela
