# Images and image files (EXR, PFM, PNG; read also JPEG and HDR); captions and the contact sheet
# of `candela compare`.
list(APPEND CANDELA_SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/image_io.cpp
  ${CMAKE_CURRENT_LIST_DIR}/image_format.cpp
  ${CMAKE_CURRENT_LIST_DIR}/image_exr.cpp
  ${CMAKE_CURRENT_LIST_DIR}/image_pfm.cpp
  ${CMAKE_CURRENT_LIST_DIR}/image_stb.cpp
  ${CMAKE_CURRENT_LIST_DIR}/caption_font.cpp
  ${CMAKE_CURRENT_LIST_DIR}/contact_sheet.cpp
)
