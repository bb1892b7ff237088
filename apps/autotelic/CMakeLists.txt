add_executable(autotelic main.cpp serve_cli.cpp sweep_cli.cpp)
target_link_libraries(autotelic PRIVATE autotelic::view CLI11::CLI11)
