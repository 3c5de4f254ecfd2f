list(APPEND CANDELA_SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/intersect.cpp
  ${CMAKE_CURRENT_LIST_DIR}/accel.cpp
  ${CMAKE_CURRENT_LIST_DIR}/instance_transforms.cpp
  ${CMAKE_CURRENT_LIST_DIR}/accel/primitives.cpp
  ${CMAKE_CURRENT_LIST_DIR}/accel/structure.cpp
  ${CMAKE_CURRENT_LIST_DIR}/accel/brute_force.cpp
  ${CMAKE_CURRENT_LIST_DIR}/accel/bvh.cpp
  ${CMAKE_CURRENT_LIST_DIR}/accel/kd_tree.cpp
  ${CMAKE_CURRENT_LIST_DIR}/accel/uniform_grid.cpp
  ${CMAKE_CURRENT_LIST_DIR}/triangle_hit.cpp
  ${CMAKE_CURRENT_LIST_DIR}/scene_bounds.cpp
  ${CMAKE_CURRENT_LIST_DIR}/surface_points.cpp
  ${CMAKE_CURRENT_LIST_DIR}/point_kd_tree.cpp
)
