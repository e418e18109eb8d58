# mkdata writes data/*.PCX; mksheet draws docs/textures.png from them.
add_executable(mkdata mkdata.cpp art.cpp textures.cpp faces.cpp)
target_link_libraries(mkdata rc_core)
target_compile_options(mkdata PRIVATE -Wall -Wextra)

find_package(PNG REQUIRED)
add_executable(mksheet mksheet.cpp)
target_link_libraries(mksheet rc_core PNG::PNG)
target_compile_options(mksheet PRIVATE -Wall -Wextra)
