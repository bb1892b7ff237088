configure_file(version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/include/autotelic/run/version.hpp @ONLY)

add_library(autotelic_run config.cpp experiment.cpp checkpoint.cpp learner.cpp live.cpp network_file.cpp output.cpp
            recording.cpp report.cpp session.cpp svg.cpp tracker.cpp world.cpp)
add_library(autotelic::run ALIAS autotelic_run)
target_include_directories(autotelic_run PUBLIC ${CMAKE_CURRENT_BINARY_DIR}/include)
target_include_directories(autotelic_run SYSTEM PRIVATE ${STB_INCLUDE_DIR})
target_link_libraries(autotelic_run PUBLIC autotelic::sim autotelic::learn PRIVATE tomlplusplus::tomlplusplus)
# stb's implementation is compiled here; its own code is not ours to warn about.
set_source_files_properties(output.cpp PROPERTIES COMPILE_OPTIONS "-Wno-missing-field-initializers")
