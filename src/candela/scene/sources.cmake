list(APPEND CANDELA_SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/scene.cpp
  ${CMAKE_CURRENT_LIST_DIR}/density_grid.cpp
  ${CMAKE_CURRENT_LIST_DIR}/vdb_file.cpp
  ${CMAKE_CURRENT_LIST_DIR}/json_reader.cpp
  ${CMAKE_CURRENT_LIST_DIR}/scene_limits.cpp
  ${CMAKE_CURRENT_LIST_DIR}/scene_magnitudes.cpp
  ${CMAKE_CURRENT_LIST_DIR}/load_scene.cpp
  ${CMAKE_CURRENT_LIST_DIR}/convert_scene.cpp
  ${CMAKE_CURRENT_LIST_DIR}/scene_json.cpp
  ${CMAKE_CURRENT_LIST_DIR}/scene_json_materials.cpp
  ${CMAKE_CURRENT_LIST_DIR}/scene_json_media.cpp
  ${CMAKE_CURRENT_LIST_DIR}/scene_json_lights.cpp
  ${CMAKE_CURRENT_LIST_DIR}/scene_json_shapes.cpp
  ${CMAKE_CURRENT_LIST_DIR}/scene_json_textures.cpp
  ${CMAKE_CURRENT_LIST_DIR}/scene_json_fog.cpp
  ${CMAKE_CURRENT_LIST_DIR}/conductor_presets.cpp
  ${CMAKE_CURRENT_LIST_DIR}/transform.cpp
  ${CMAKE_CURRENT_LIST_DIR}/triangulate.cpp
  ${CMAKE_CURRENT_LIST_DIR}/instances.cpp
  ${CMAKE_CURRENT_LIST_DIR}/scene_json_instances.cpp
  ${CMAKE_CURRENT_LIST_DIR}/importers/imported_scene.cpp
  ${CMAKE_CURRENT_LIST_DIR}/importers/obj_importer.cpp
  # One file (or folder) per format; each helper adds its own lines below its heading.
  # pbrt-v4
  ${CMAKE_CURRENT_LIST_DIR}/importers/pbrt_importer.cpp
  ${CMAKE_CURRENT_LIST_DIR}/importers/pbrt/camera.cpp
  ${CMAKE_CURRENT_LIST_DIR}/importers/pbrt/context.cpp
  ${CMAKE_CURRENT_LIST_DIR}/importers/pbrt/directives.cpp
  ${CMAKE_CURRENT_LIST_DIR}/importers/pbrt/lights.cpp
  ${CMAKE_CURRENT_LIST_DIR}/importers/pbrt/materials.cpp
  ${CMAKE_CURRENT_LIST_DIR}/importers/pbrt/params.cpp
  ${CMAKE_CURRENT_LIST_DIR}/importers/pbrt/shapes.cpp
  ${CMAKE_CURRENT_LIST_DIR}/importers/pbrt/spectra.cpp
  ${CMAKE_CURRENT_LIST_DIR}/importers/pbrt/textures.cpp
  ${CMAKE_CURRENT_LIST_DIR}/importers/pbrt/tokenizer.cpp
  ${CMAKE_CURRENT_LIST_DIR}/importers/pbrt/transforms.cpp
  # Mitsuba 3
  ${CMAKE_CURRENT_LIST_DIR}/importers/mitsuba_importer.cpp
  ${CMAKE_CURRENT_LIST_DIR}/importers/mitsuba/mitsuba_xml.cpp
  ${CMAKE_CURRENT_LIST_DIR}/importers/mitsuba/mitsuba_values.cpp
  ${CMAKE_CURRENT_LIST_DIR}/importers/mitsuba/mitsuba_materials.cpp
  ${CMAKE_CURRENT_LIST_DIR}/importers/mitsuba/mitsuba_shapes.cpp
  ${CMAKE_CURRENT_LIST_DIR}/importers/mitsuba/mitsuba_serialized.cpp
  ${CMAKE_CURRENT_LIST_DIR}/importers/mitsuba/mitsuba_sensor.cpp
  ${CMAKE_CURRENT_LIST_DIR}/importers/mitsuba/mitsuba_emitters.cpp
  # Tungsten
  ${CMAKE_CURRENT_LIST_DIR}/importers/tungsten_importer.cpp
  ${CMAKE_CURRENT_LIST_DIR}/importers/tungsten/complex_ior_table.cpp
  ${CMAKE_CURRENT_LIST_DIR}/importers/tungsten/tungsten_bsdfs.cpp
  ${CMAKE_CURRENT_LIST_DIR}/importers/tungsten/tungsten_camera.cpp
  ${CMAKE_CURRENT_LIST_DIR}/importers/tungsten/tungsten_mesh.cpp
  ${CMAKE_CURRENT_LIST_DIR}/importers/tungsten/tungsten_primitives.cpp
  ${CMAKE_CURRENT_LIST_DIR}/importers/tungsten/tungsten_textures.cpp
  ${CMAKE_CURRENT_LIST_DIR}/importers/tungsten/tungsten_transform.cpp
  ${CMAKE_CURRENT_LIST_DIR}/importers/tungsten/wo3_reader.cpp
  # PLY / glTF / mesh files
  ${CMAKE_CURRENT_LIST_DIR}/scene_json_meshfiles.cpp
  ${CMAKE_CURRENT_LIST_DIR}/importers/ply_reader.cpp
  ${CMAKE_CURRENT_LIST_DIR}/importers/ply_writer.cpp
  ${CMAKE_CURRENT_LIST_DIR}/importers/gltf_importer.cpp
  ${CMAKE_CURRENT_LIST_DIR}/importers/gltf_accessors.cpp
  ${CMAKE_CURRENT_LIST_DIR}/importers/gltf_materials.cpp
)
