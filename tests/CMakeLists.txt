find_package(GTest REQUIRED)
add_executable(unit_tests unit/test_rtlib.cpp unit/test_text.cpp unit/test_scene.cpp)
target_link_libraries(unit_tests rc_core GTest::gtest_main)
target_compile_definitions(unit_tests PRIVATE RC_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
include(GoogleTest)
gtest_discover_tests(unit_tests)

# PCX codec and the committed data/ files (read from the source tree).
add_executable(pcx_tests unit/test_pcx.cpp)
target_link_libraries(pcx_tests rc_core GTest::gtest_main)
target_compile_definitions(pcx_tests PRIVATE RC_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(pcx_tests)
