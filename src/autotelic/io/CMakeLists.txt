find_package(nlohmann_json 3 REQUIRED)
add_library(autotelic_io agent_run.cpp agent_task.cpp atomic_file.cpp checkpoint.cpp frames.cpp network_file.cpp
            recording_file.cpp run_folder.cpp session.cpp sweep.cpp)
add_library(autotelic::io ALIAS autotelic_io)
target_link_libraries(autotelic_io PUBLIC autotelic::experiment PRIVATE nlohmann_json::nlohmann_json
                      tomlplusplus::tomlplusplus)
target_include_directories(autotelic_io SYSTEM PRIVATE ${STB_INCLUDE_DIR})
# stb's implementation is compiled here; its own code is not ours to warn about.
set_source_files_properties(frames.cpp PROPERTIES COMPILE_OPTIONS "-Wno-missing-field-initializers")
