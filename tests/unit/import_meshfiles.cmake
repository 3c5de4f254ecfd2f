# PLY and glTF 2.0 (src/candela/scene/importers/ply_*.h, gltf_*.h; the `ply` and `gltf` shapes):
# PLY write -> read bit for bit, ascii/binary/polygons/bad files, a PLY cube rendered against the
# same `mesh`; glTF nodes, materials, textures, lights, camera, .glb, bad files.
candela_add_test(import_meshfiles_test
  ${CMAKE_CURRENT_LIST_DIR}/ply_reader_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/ply_render_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/gltf_importer_test.cpp
)
