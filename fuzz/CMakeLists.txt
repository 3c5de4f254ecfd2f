# libFuzzer harnesses (docs/RELIABILITY.md): one executable per input format, built only with
# -DCANDELA_FUZZ=ON (clang; the preset "fuzz" of CMakePresets.json, scripts/fuzz.sh). The library
# is compiled with -fsanitize=fuzzer-no-link (coverage instrumentation only,
# src/candela/CMakeLists.txt); these executables alone link libFuzzer's main.
add_library(candela_fuzz_common STATIC fuzz_common.cpp)
target_link_libraries(candela_fuzz_common PUBLIC candela)

add_custom_target(candela_fuzz_targets)
foreach(target scene_json pbrt mitsuba tungsten obj ply gltf image checkpoint lpe)
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_link_libraries(fuzz_${target} PRIVATE candela_fuzz_common)
  target_compile_definitions(fuzz_${target} PRIVATE CANDELA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  add_dependencies(candela_fuzz_targets fuzz_${target})
endforeach()
