add_library(autotelic_view live.cpp report.cpp report_compare.cpp report_figures.cpp report_pictures.cpp
            report_stats.cpp svg.cpp sweep_aggregate.cpp)
add_library(autotelic::view ALIAS autotelic_view)
target_link_libraries(autotelic_view PUBLIC autotelic::io)
target_include_directories(autotelic_view SYSTEM PRIVATE ${STB_INCLUDE_DIR})
