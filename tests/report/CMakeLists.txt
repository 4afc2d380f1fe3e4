cdem_test(report_unit test_forrestal.cpp test_ini.cpp test_markdown.cpp test_radial_cracks.cpp test_resistance.cpp)

cdem_test(report_tools test_report_tool.cpp test_patches_tool.cpp)
target_include_directories(report_tools PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
                           ${PROJECT_SOURCE_DIR}/tests/common)
add_dependencies(report_tools cdem-report cdem-patches)
