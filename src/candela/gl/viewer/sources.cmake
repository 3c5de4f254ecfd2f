# The viewer (`candela view`): GLFW window, Dear ImGui panels, on top of the gl module.
list(APPEND CANDELA_VIEWER_SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/orbit_camera.cpp
  ${CMAKE_CURRENT_LIST_DIR}/scene_edits.cpp
  ${CMAKE_CURRENT_LIST_DIR}/cpu_preview.cpp
  ${CMAKE_CURRENT_LIST_DIR}/viewer_panels.cpp
  ${CMAKE_CURRENT_LIST_DIR}/viewer.cpp
)
