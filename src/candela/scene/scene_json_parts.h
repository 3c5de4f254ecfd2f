// The parts of the scene loader (scene_json.cpp ties them together). Private to scene/.
#pragma once

#include <string>
#include <vector>

#include "candela/scene/json_reader.h"
#include "candela/scene/scene.h"
#include "candela/scene/transform.h"

namespace candela::scene_json {

// "materials": an object of name -> {type, ...}; appends to scene.materials in file order.
void read_materials(const Node& node, Scene& scene);

// A material colour `key` of `material`: g (grey), [r, g, b] or a texture object (appended to
// scene.textures; its image file read into scene.texture_images unless already there).
// `fallback` if the key is absent.
ColorParam colour_param_or(const Node& material, const char* key, const ColorParam& fallback,
                           Scene& scene);
// The same for a reflectance, with a warning for values above 1 (they create energy; allowed,
// since some tests want them, but rarely meant).
ColorParam reflectance_param_or(const Node& material, const char* key, const ColorParam& fallback,
                                Scene& scene);

// "lights": an array of {type, ...}.
void read_lights(const Node& node, Scene& scene);

// "shapes": an array of {type, material, transform, ...}. Materials named in the file are
// scene.materials[0, file_material_count); OBJ MTL materials are appended after them.
void read_shapes(const Node& node, Scene& scene, int file_material_count);

// A shape's "transform": {scale, rotate, translate} or {matrix} (scene_json_shapes.cpp).
Transform read_shape_transform(const Node& node);

// "objects": name -> array of shapes (scene_json_instances.cpp); before "shapes", which places
// them with "instance" shapes (read_instance, called by read_shapes).
void read_objects(const Node& node, Scene& scene, int file_material_count);
void read_instance(const Node& shape, Scene& scene);

// "fog": OpenGL 2.1 fog (scene_json_fog.cpp).
void read_fog(const Node& node, Scene& scene);
// "media": name -> {type, sigma_a, sigma_s, g, ...} (scene_json_media.cpp); before "shapes".
void read_media(const Node& node, Scene& scene);
// The index of the medium a string node names; else "unknown medium 'x'; ... defined media: ...".
int find_medium(const Node& node, const Scene& scene);
// A shape's "interior" and "exterior" into out (after its geometry: a mesh must be closed).
void read_shape_media(const Node& shape, const Scene& scene, Shape& out);

// An absolute path for a file named in the scene, relative to the scene file's folder.
std::string resolve_path(const FileContext& context, const std::string& name);

}  // namespace candela::scene_json
