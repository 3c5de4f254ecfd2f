# What real files need, in the native format (issue 14 item 2): colours as one number, non-planar
# polygons, emitters that light the rest of their own mesh, and the OBJ/MTL constructs of real
# files (tests/data/obj/).
candela_add_test(native_format_test
  ${CMAKE_CURRENT_LIST_DIR}/native_colour_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/native_polygon_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/native_obj_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/native_emitter_test.cpp
)
