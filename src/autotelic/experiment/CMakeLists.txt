add_library(autotelic_experiment config.cpp controllers.cpp frames.cpp recording.cpp run.cpp step.cpp trial_spec.cpp)
add_library(autotelic::experiment ALIAS autotelic_experiment)
target_link_libraries(autotelic_experiment PUBLIC autotelic::agent PRIVATE tomlplusplus::tomlplusplus)
