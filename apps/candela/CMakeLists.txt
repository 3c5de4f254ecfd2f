add_executable(candela_cli main.cpp render_command.cpp info_command.cpp compare_command.cpp compare_reference.cpp convert_command.cpp
               view_command.cpp render_output.cpp)
set_target_properties(candela_cli PROPERTIES OUTPUT_NAME candela RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_link_libraries(candela_cli PRIVATE candela candela_viewer CLI11::CLI11)
