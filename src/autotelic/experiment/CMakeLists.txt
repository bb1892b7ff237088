add_library(autotelic_experiment config.cpp config_check.cpp config_read.cpp config_write.cpp toml_value.cpp controllers.cpp env.cpp vector_env.cpp frames.cpp recording.cpp run.cpp step.cpp trial_spec.cpp)
add_library(autotelic::experiment ALIAS autotelic_experiment)
find_package(Threads REQUIRED)
target_link_libraries(autotelic_experiment PUBLIC autotelic::agent Threads::Threads PRIVATE tomlplusplus::tomlplusplus)
