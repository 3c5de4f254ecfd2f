list(APPEND CANDELA_SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/scene.cpp
  ${CMAKE_CURRENT_LIST_DIR}/json_reader.cpp
  ${CMAKE_CURRENT_LIST_DIR}/load_scene.cpp
  ${CMAKE_CURRENT_LIST_DIR}/scene_json.cpp
  ${CMAKE_CURRENT_LIST_DIR}/scene_json_materials.cpp
  ${CMAKE_CURRENT_LIST_DIR}/scene_json_lights.cpp
  ${CMAKE_CURRENT_LIST_DIR}/scene_json_shapes.cpp
  ${CMAKE_CURRENT_LIST_DIR}/scene_json_textures.cpp
  ${CMAKE_CURRENT_LIST_DIR}/conductor_presets.cpp
  ${CMAKE_CURRENT_LIST_DIR}/transform.cpp
  ${CMAKE_CURRENT_LIST_DIR}/triangulate.cpp
  ${CMAKE_CURRENT_LIST_DIR}/importers/imported_scene.cpp
  ${CMAKE_CURRENT_LIST_DIR}/importers/obj_importer.cpp
  # One file (or folder) per format; each helper adds its own lines below its heading.
  # pbrt-v4
  ${CMAKE_CURRENT_LIST_DIR}/importers/pbrt_importer.cpp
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
  # PLY / glTF / mesh files
)
