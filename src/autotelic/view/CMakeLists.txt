# The browser page's files, built into the program (page/embed.cmake).
set(page_sources ${CMAKE_CURRENT_SOURCE_DIR}/page/serve.html ${CMAKE_CURRENT_SOURCE_DIR}/page/serve.js
                 ${CMAKE_CURRENT_SOURCE_DIR}/page/serve.css)
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/serve_page.cpp
  COMMAND ${CMAKE_COMMAND} -DHTML=${CMAKE_CURRENT_SOURCE_DIR}/page/serve.html
          -DJS=${CMAKE_CURRENT_SOURCE_DIR}/page/serve.js -DCSS=${CMAKE_CURRENT_SOURCE_DIR}/page/serve.css
          -DOUT=${CMAKE_CURRENT_BINARY_DIR}/serve_page.cpp -P ${CMAKE_CURRENT_SOURCE_DIR}/page/embed.cmake
  DEPENDS ${page_sources} ${CMAKE_CURRENT_SOURCE_DIR}/page/embed.cmake
  COMMENT "Embedding the browser page")

# Debian's cpp-httplib (libcpp-httplib-dev) is a compiled library: its pkg-config file gives the defines it
# was built with, which its header must see alike.
find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
find_package(nlohmann_json 3 REQUIRED)

add_library(autotelic_view live.cpp report.cpp report_compare.cpp report_figures.cpp report_pictures.cpp
            report_stats.cpp serve.cpp serve_data.cpp serve_feed.cpp serve_paths.cpp svg.cpp
            sweep_aggregate.cpp
            ${CMAKE_CURRENT_BINARY_DIR}/serve_page.cpp)
add_library(autotelic::view ALIAS autotelic_view)
target_link_libraries(autotelic_view PUBLIC autotelic::io PRIVATE PkgConfig::HTTPLIB
                      nlohmann_json::nlohmann_json)
target_include_directories(autotelic_view SYSTEM PRIVATE ${STB_INCLUDE_DIR})
