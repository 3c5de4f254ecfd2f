list(APPEND CANDELA_SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/intersect.cpp
  ${CMAKE_CURRENT_LIST_DIR}/accel.cpp
  ${CMAKE_CURRENT_LIST_DIR}/triangle_hit.cpp
  ${CMAKE_CURRENT_LIST_DIR}/scene_bounds.cpp
  ${CMAKE_CURRENT_LIST_DIR}/surface_points.cpp
  ${CMAKE_CURRENT_LIST_DIR}/point_kd_tree.cpp
)
