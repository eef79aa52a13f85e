# The CLI's pieces live in a small library so that tests can drive them without a process.
add_library(fibtree_cli_lib STATIC report.cpp svg.cpp bench.cpp campaign.cpp run_table.cpp view.cpp view_assets.cpp)
target_include_directories(fibtree_cli_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(fibtree_cli_lib PUBLIC fibtree::scenarios nlohmann_json::nlohmann_json PRIVATE yaml-cpp fibtree_options)

# `fibtree view` inlines Debian's three.js (libjs-three) into its pages; the files are built in.
set(FIBTREE_THREE_DIR /usr/share/javascript/three CACHE PATH "Where libjs-three installed three.js")
set(three_js ${FIBTREE_THREE_DIR}/three.min.js)
set(orbit_controls_js ${FIBTREE_THREE_DIR}/examples/js/controls/OrbitControls.js)
if(NOT EXISTS ${three_js} OR NOT EXISTS ${orbit_controls_js})
  message(FATAL_ERROR "three.js not found under ${FIBTREE_THREE_DIR}: install libjs-three (scripts/install-deps.sh)")
endif()
set_source_files_properties(view_assets.cpp PROPERTIES
  COMPILE_DEFINITIONS "FIBTREE_THREE_JS=\"${three_js}\";FIBTREE_ORBIT_CONTROLS_JS=\"${orbit_controls_js}\";FIBTREE_VIEW_PAGE_HTML=\"${CMAKE_CURRENT_SOURCE_DIR}/view_page.html\""
  OBJECT_DEPENDS "${three_js};${orbit_controls_js};${CMAKE_CURRENT_SOURCE_DIR}/view_page.html")

add_executable(fibtree main.cpp)
target_link_libraries(fibtree PRIVATE fibtree_cli_lib CLI11::CLI11 fibtree_options)
