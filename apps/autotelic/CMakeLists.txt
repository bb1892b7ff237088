add_executable(autotelic main.cpp)
target_link_libraries(autotelic PRIVATE autotelic::run CLI11::CLI11)
