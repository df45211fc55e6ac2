add_executable(grist main.cpp repeat_command.cpp)
target_link_libraries(grist PRIVATE grist_lib CLI11::CLI11 grist_warnings)
target_compile_options(grist PRIVATE ${GRIST_OPT_FLAGS})
