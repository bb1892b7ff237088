add_library(autotelic_sim arena.cpp camera.cpp geometry.cpp motor.cpp world.cpp senses/heading.cpp senses/registry.cpp senses/sonar.cpp)
add_library(autotelic::sim ALIAS autotelic_sim)
target_link_libraries(autotelic_sim PUBLIC autotelic::core)
