# libFuzzer targets (clang only): configure with CXX=clang++ -DAUTOTELIC_FUZZ=ON, or run scripts/fuzz.
foreach(target config_fuzz checkpoint_fuzz network_fuzz)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE autotelic::io)
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
add_executable(make_corpus make_corpus.cpp)
target_link_libraries(make_corpus PRIVATE autotelic::io)
