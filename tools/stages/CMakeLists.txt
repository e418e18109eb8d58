# stages renders one POV stage by stage (docs/pipeline.md's pictures).
add_executable(stages stages.cpp)
target_link_libraries(stages rc_core)
target_compile_options(stages PRIVATE -Wall -Wextra)
