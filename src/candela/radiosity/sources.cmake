# The radiosity module (integrators/radiosity.cpp drives it): meshing into patch quadtrees, form
# factors (analytic, hemicube, ray cast), the full-matrix solvers, hierarchical radiosity,
# direct light, display and PLY export.
list(APPEND CANDELA_SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/meshing.cpp
  ${CMAKE_CURRENT_LIST_DIR}/patch_lookup.cpp
  ${CMAKE_CURRENT_LIST_DIR}/polygon_form_factor.cpp
  ${CMAKE_CURRENT_LIST_DIR}/hemicube.cpp
  ${CMAKE_CURRENT_LIST_DIR}/raycast_form_factor.cpp
  ${CMAKE_CURRENT_LIST_DIR}/full_matrix.cpp
  ${CMAKE_CURRENT_LIST_DIR}/reciprocity.cpp
  ${CMAKE_CURRENT_LIST_DIR}/solvers.cpp
  ${CMAKE_CURRENT_LIST_DIR}/hierarchical.cpp
  ${CMAKE_CURRENT_LIST_DIR}/direct_light.cpp
  ${CMAKE_CURRENT_LIST_DIR}/display.cpp
  ${CMAKE_CURRENT_LIST_DIR}/indirect_field.cpp
  ${CMAKE_CURRENT_LIST_DIR}/bounce_terms.cpp
  ${CMAKE_CURRENT_LIST_DIR}/ply_export.cpp
)
