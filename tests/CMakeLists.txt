include(GoogleTest)

# autotelic_test(NAME LIB...): tests/NAME.cpp linked to the given autotelic libraries.
function(autotelic_test name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE AUTOTELIC_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
  if(TARGET autotelic)
    target_compile_definitions(${name} PRIVATE AUTOTELIC_BIN="$<TARGET_FILE:autotelic>")
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

autotelic_test(rng_test autotelic::core)
autotelic_test(motor_test autotelic::sim)
autotelic_test(arena_test autotelic::sim)
autotelic_test(camera_test autotelic::sim)
