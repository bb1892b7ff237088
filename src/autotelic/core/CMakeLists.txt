add_library(autotelic_core rng.cpp image.cpp)
add_library(autotelic::core ALIAS autotelic_core)
target_include_directories(autotelic_core PUBLIC ${PROJECT_SOURCE_DIR}/src)
