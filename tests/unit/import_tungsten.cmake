# The Tungsten JSON importer (src/candela/scene/importers/tungsten*): small files written for the
# tests (tests/data/import/tungsten/), bad files, and Bitterli's Cornell box against Tungsten's
# reference render (reference_image_util.h).
candela_add_test(import_tungsten_test
  ${CMAKE_CURRENT_LIST_DIR}/import_tungsten_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/import_tungsten_render_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/import_tungsten_cornell_test.cpp
)
