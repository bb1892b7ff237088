# autotelic_bench(NAME LIB...): bench/NAME.cpp, a Google Benchmark program in build/bin.
function(autotelic_bench name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${ARGN} benchmark::benchmark_main)
endfunction()
autotelic_bench(srn_bench autotelic::learn)
autotelic_bench(world_bench autotelic::sim)
autotelic_bench(step_bench autotelic::view)
autotelic_bench(report_bench autotelic::view)
