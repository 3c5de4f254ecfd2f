# pbrt-v4 importer (src/candela/scene/importers/pbrt/): parsing, transforms, materials, lights,
# the camera's handedness, errors, and Bitterli's Cornell box against Tungsten's reference.
candela_add_test(import_pbrt_test
  ${CMAKE_CURRENT_LIST_DIR}/import_pbrt_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/import_pbrt_errors_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/import_pbrt_render_test.cpp
)
target_include_directories(import_pbrt_test PRIVATE ${CMAKE_CURRENT_LIST_DIR}/../analytic)
