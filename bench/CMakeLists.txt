# candela_bench: Google Benchmark cases of docs/PERFORMANCE.md (Embree ray throughput and whole
# `local` renders against raw Embree). Run from anywhere; scene paths are compiled in.
add_executable(candela_bench
  bench_scenes.cpp
  raw_trace.cpp
  embree_bench.cpp
  render_bench.cpp
  local_breakdown_bench.cpp
  path_bench.cpp
  radiosity_bench.cpp
  photon_bench.cpp
  light_bench.cpp
  gl_bench.cpp
  ply_load_bench.cpp)
target_link_libraries(candela_bench PRIVATE candela benchmark::benchmark benchmark::benchmark_main)
target_compile_definitions(candela_bench PRIVATE
  CANDELA_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  CANDELA_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")

# accel_bench: the tables of docs/ACCELERATION.md (render.accel's structures side by side).
add_executable(accel_bench accel_bench.cpp bench_scenes.cpp)
target_link_libraries(accel_bench PRIVATE candela)
target_compile_definitions(accel_bench PRIVATE
  CANDELA_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  CANDELA_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")
