# The headless OpenGL backend (`gl` integrator). The viewer (GLFW + Dear ImGui) is in viewer/.
list(APPEND CANDELA_SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/headless_context.cpp
  ${CMAKE_CURRENT_LIST_DIR}/gl_camera.cpp
  ${CMAKE_CURRENT_LIST_DIR}/gl_lights.cpp
  ${CMAKE_CURRENT_LIST_DIR}/gl_program.cpp
  ${CMAKE_CURRENT_LIST_DIR}/per_fragment_shader.cpp
  ${CMAKE_CURRENT_LIST_DIR}/gl_fog.cpp
  ${CMAKE_CURRENT_LIST_DIR}/gl_geometry.cpp
  ${CMAKE_CURRENT_LIST_DIR}/gl_renderer.cpp
  ${CMAKE_CURRENT_LIST_DIR}/gl_radiosity.cpp
  ${CMAKE_CURRENT_LIST_DIR}/gl_integrator.cpp
)
