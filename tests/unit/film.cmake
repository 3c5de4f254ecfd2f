candela_add_test(film_test ${CMAKE_CURRENT_LIST_DIR}/film_test.cpp
                 ${CMAKE_CURRENT_LIST_DIR}/reference_comparison_test.cpp
                 ${CMAKE_CURRENT_LIST_DIR}/contact_sheet_test.cpp)
# The test inspects the written files with OpenEXR and stb directly, not only through candela.
target_link_libraries(film_test PRIVATE OpenEXR::OpenEXR)
target_include_directories(film_test SYSTEM PRIVATE ${STB_INCLUDE_DIR})
