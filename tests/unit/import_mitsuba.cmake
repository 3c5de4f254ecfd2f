# Mitsuba 3 XML importer (src/candela/scene/importers/mitsuba*): documents, shapes, serialized
# meshes, errors, and renders against hand-written candela scenes.
candela_add_test(import_mitsuba_test
  ${CMAKE_CURRENT_LIST_DIR}/import_mitsuba_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/import_mitsuba_shapes_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/import_mitsuba_render_test.cpp
)
target_link_libraries(import_mitsuba_test PRIVATE ZLIB::ZLIB)
