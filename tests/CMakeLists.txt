include(GoogleTest)

# autotelic_test(NAME LIB...): tests/NAME.cpp linked to the given autotelic libraries.
function(autotelic_test name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE AUTOTELIC_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
  if(TARGET autotelic)
    target_compile_definitions(${name} PRIVATE AUTOTELIC_BIN="$<TARGET_FILE:autotelic>")
    add_dependencies(${name} autotelic)
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

autotelic_test(rng_test autotelic::core)
autotelic_test(motor_test autotelic::sim)
autotelic_test(arena_test autotelic::sim)
autotelic_test(camera_test autotelic::sim)
autotelic_test(srn_test autotelic::learn)
target_sources(srn_test PRIVATE alloc_counter.cpp)
autotelic_test(crbp_test autotelic::learn)
autotelic_test(reinforcement_test autotelic::learn)
target_sources(reinforcement_test PRIVATE alloc_counter.cpp)
autotelic_test(config_test autotelic::run)
autotelic_test(tracker_test autotelic::run)
autotelic_test(cli_test autotelic::run)
autotelic_test(experiment_test autotelic::run)
autotelic_test(checkpoint_test autotelic::run)
autotelic_test(recording_test autotelic::run)
autotelic_test(report_test autotelic::view)
autotelic_test(run_folder_test autotelic::io)
autotelic_test(live_test autotelic::run)
# Opens a report in headless Chromium (scripts/deps installs it); skips when /usr/bin/chromium is absent.
autotelic_test(report_browser_test autotelic::view)

add_test(NAME kill_resume
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/kill_resume_test.sh $<TARGET_FILE:autotelic>
                 ${CMAKE_CURRENT_SOURCE_DIR}/data/tiny_learner.toml 4 7)
set_tests_properties(kill_resume PROPERTIES TIMEOUT 600)
