// What the viewer changes in a scene, and how it saves the result: lights moved on a circle
// (the seed chapter's exercise 6.3, "light sources that move in the scene"), materials edited
// through their OpenGL coefficients, and the scene file rewritten with the edits.
#pragma once

#include <string>

#include "candela/scene/scene.h"

namespace candela {

// Turns a light by `angle` radians about the vertical (+y) axis through `centre`: positions and
// directions rotate; an environment light is unchanged.
void rotate_light_about_y(Light& light, const Vec3& centre, double angle);

// A material's OpenGL coefficients (k_a, k_d, k_s, n_s) as an editable phong material, keeping
// its emission. Textured colours cannot be edited (returns false).
bool editable_phong(const Material& material, PhongMaterial* out);

// Writes the scene file `scene.path` with the camera, lights and materials of `scene` (which was
// loaded from it and edited) to `json_path`. Relative file names in it are rewritten relative
// to `json_path`'s folder, so that the saved file loads with load_scene. Throws InputError if the
// file cannot be read or written.
void save_edited_scene(const Scene& scene, const std::string& json_path);

}  // namespace candela
