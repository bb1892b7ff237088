configure_file(version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/include/autotelic/core/version.hpp @ONLY)
add_library(autotelic_core rng.cpp image.cpp nearest.cpp)
add_library(autotelic::core ALIAS autotelic_core)
target_include_directories(autotelic_core PUBLIC ${PROJECT_SOURCE_DIR}/src ${CMAKE_CURRENT_BINARY_DIR}/include)
