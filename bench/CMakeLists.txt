# autotelic_bench(NAME LIB...): bench/NAME.cpp, a Google Benchmark program in build/bin.
function(autotelic_bench name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${ARGN} benchmark::benchmark_main)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)  # tests/scenes.hpp
  target_compile_definitions(${name} PRIVATE AUTOTELIC_CONFIGS="${PROJECT_SOURCE_DIR}/configs")
endfunction()
autotelic_bench(srn_bench autotelic::learn)
autotelic_bench(world_bench autotelic::sim)
autotelic_bench(step_bench autotelic::view)
autotelic_bench(report_bench autotelic::view)
autotelic_bench(env_bench autotelic::experiment)
