# Scene loader (src/candela/scene/): JSON validation, shapes, OBJ import, transforms, triangulation.
candela_add_test(scene_test
  ${CMAKE_CURRENT_LIST_DIR}/scene_json_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/scene_json_materials_lights_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/scene_json_shapes_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/scene_json_fog_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/json_reader_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/triangulate_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/transform_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/density_grid_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/vdb_file_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/scene_json_media_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/scene_json_subsurface_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/scene_limits_test.cpp
)
# vdb_file_test.cpp writes its VDB files with OpenVDB itself.
target_link_libraries(scene_test PRIVATE OpenVDB::openvdb)
# oneTBB's concurrent_hash_map (inside OpenVDB's accessor registry) downcasts its sentinel
# pointer 0x3 (rehash_req): clang's UBSan alignment check stops there in third-party header
# code, so that one check is off for the two files that instantiate it (src/candela/CMakeLists.txt).
if(CANDELA_SANITIZE)
  set_source_files_properties(${CMAKE_CURRENT_LIST_DIR}/vdb_file_test.cpp PROPERTIES
                              COMPILE_OPTIONS -fno-sanitize=alignment)
endif()
