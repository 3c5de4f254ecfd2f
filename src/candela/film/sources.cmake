list(APPEND CANDELA_SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/film.cpp
  ${CMAKE_CURRENT_LIST_DIR}/image_io.cpp
  ${CMAKE_CURRENT_LIST_DIR}/image_format.cpp
  ${CMAKE_CURRENT_LIST_DIR}/image_exr.cpp
  ${CMAKE_CURRENT_LIST_DIR}/image_pfm.cpp
  ${CMAKE_CURRENT_LIST_DIR}/image_stb.cpp
)
