# The top layer: the integrator registry, the settings check, one render from a Scene to a Film,
# and the comparison of two renders (docs/ARCHITECTURE.md).
list(APPEND CANDELA_SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/registry.cpp
  ${CMAKE_CURRENT_LIST_DIR}/settings_check.cpp
  ${CMAKE_CURRENT_LIST_DIR}/render_job.cpp
  ${CMAKE_CURRENT_LIST_DIR}/render_overrides.cpp
  ${CMAKE_CURRENT_LIST_DIR}/compare.cpp
)
