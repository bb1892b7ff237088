add_library(autotelic_learn srn.cpp crbp.cpp reinforcement.cpp)
add_library(autotelic::learn ALIAS autotelic_learn)
target_link_libraries(autotelic_learn PUBLIC autotelic::core)
