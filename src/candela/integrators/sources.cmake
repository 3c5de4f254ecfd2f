list(APPEND CANDELA_SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/settings_schema.cpp
  ${CMAKE_CURRENT_LIST_DIR}/settings_catalogue.cpp
  ${CMAKE_CURRENT_LIST_DIR}/opengl_lighting.cpp
  ${CMAKE_CURRENT_LIST_DIR}/opengl_fog.cpp
  ${CMAKE_CURRENT_LIST_DIR}/local_shading.cpp
  ${CMAKE_CURRENT_LIST_DIR}/local.cpp
  ${CMAKE_CURRENT_LIST_DIR}/ray_tree.cpp
  ${CMAKE_CURRENT_LIST_DIR}/whitted.cpp
  ${CMAKE_CURRENT_LIST_DIR}/path.cpp
  ${CMAKE_CURRENT_LIST_DIR}/path_volume.cpp
  ${CMAKE_CURRENT_LIST_DIR}/radiosity.cpp
  ${CMAKE_CURRENT_LIST_DIR}/monte_carlo_setup.cpp
  ${CMAKE_CURRENT_LIST_DIR}/photon.cpp
  ${CMAKE_CURRENT_LIST_DIR}/photon_media.cpp
  ${CMAKE_CURRENT_LIST_DIR}/sppm.cpp
  ${CMAKE_CURRENT_LIST_DIR}/sppm_variance.cpp
)
