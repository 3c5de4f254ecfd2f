list(APPEND CANDELA_SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/local_lights.cpp
  ${CMAKE_CURRENT_LIST_DIR}/environment.cpp
  ${CMAKE_CURRENT_LIST_DIR}/emitters.cpp
  ${CMAKE_CURRENT_LIST_DIR}/light_sampler.cpp
  ${CMAKE_CURRENT_LIST_DIR}/light_emission.cpp
)
