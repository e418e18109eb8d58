# accuracy: the precision variants against the exact grid intersection
# (docs/accuracy.md; tools/accuracy/report.js runs it).
add_executable(accuracy accuracy.cpp)
target_link_libraries(accuracy rc_core)
target_compile_options(accuracy PRIVATE -Wall -Wextra)
