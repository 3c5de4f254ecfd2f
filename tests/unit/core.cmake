candela_add_test(geometry_test ${CMAKE_CURRENT_LIST_DIR}/geometry_test.cpp
                 ${CMAKE_CURRENT_LIST_DIR}/accel_structures_test.cpp
                 ${CMAKE_CURRENT_LIST_DIR}/surface_points_test.cpp)
candela_add_test(opengl_lighting_test ${CMAKE_CURRENT_LIST_DIR}/opengl_lighting_test.cpp
                 ${CMAKE_CURRENT_LIST_DIR}/exercises_test.cpp
                 ${CMAKE_CURRENT_LIST_DIR}/opengl_fog_test.cpp)
candela_add_test(materials_test ${CMAKE_CURRENT_LIST_DIR}/materials_test.cpp
                 ${CMAKE_CURRENT_LIST_DIR}/dipole_test.cpp
                 ${CMAKE_CURRENT_LIST_DIR}/subsurface_octree_test.cpp
                 ${CMAKE_CURRENT_LIST_DIR}/exitance_cache_test.cpp)
candela_add_test(sampling_test ${CMAKE_CURRENT_LIST_DIR}/sampling_test.cpp)
candela_add_test(environment_test ${CMAKE_CURRENT_LIST_DIR}/environment_test.cpp)
# Textures (src/candela/materials/texture.h) and their scene syntax.
candela_add_test(texture_test
  ${CMAKE_CURRENT_LIST_DIR}/texture_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/texture_loader_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/texture_corruption_test.cpp
)
candela_add_test(camera_test ${CMAKE_CURRENT_LIST_DIR}/camera_test.cpp)
