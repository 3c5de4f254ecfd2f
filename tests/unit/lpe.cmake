# Light path expressions (src/candela/lpe/): parser, canonical forms and errors; the automaton on
# hand-written paths; and against std::regex on random expressions.
candela_add_test(lpe_test
  ${CMAKE_CURRENT_LIST_DIR}/lpe_parser_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/lpe_automaton_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/lpe_random_test.cpp
)
