list(APPEND CANDELA_SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/film.cpp
  ${CMAKE_CURRENT_LIST_DIR}/reference_comparison.cpp
  ${CMAKE_CURRENT_LIST_DIR}/traversal_heatmap.cpp
)
