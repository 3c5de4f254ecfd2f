#include "candela/scene/importers/imported_scene.h"

#include "candela/core/log.h"

namespace candela {

void add_import_note(ImportedScene& scene, const std::string& note) {
  log_warning("{}", note);
  scene.notes.push_back(note);
}

namespace {
double to_float(double v) {
  return static_cast<double>(static_cast<float>(v));
}
template <class V>
void round_all(std::vector<V>& values) {
  for (V& v : values)
    for (int i = 0; i < V::length(); ++i) v[i] = to_float(v[i]);
}
}  // namespace

void round_to_float(TriangleMeshShape& mesh) {
  round_all(mesh.positions);
  round_all(mesh.normals);
  round_all(mesh.uvs);
}

}  // namespace candela
