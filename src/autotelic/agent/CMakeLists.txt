add_library(autotelic_agent actor_critic.cpp external.cpp forager.cpp learner.cpp learners.cpp ppo.cpp tracker.cpp)
add_library(autotelic::agent ALIAS autotelic_agent)
target_link_libraries(autotelic_agent PUBLIC autotelic::sim autotelic::learn)
