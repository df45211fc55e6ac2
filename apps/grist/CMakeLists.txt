include(GNUInstallDirs)

add_executable(grist main.cpp repeat_command.cpp plot_command.cpp fit_command.cpp calibrate_command.cpp)
target_link_libraries(grist PRIVATE grist_lib CLI11::CLI11 grist_warnings)
target_compile_options(grist PRIVATE ${GRIST_OPT_FLAGS})
if(GRIST_HAVE_MPI)
  target_link_libraries(grist PRIVATE grist_mpi)
endif()

# grist plot runs `python3 -m grist_plot` (python/grist_plot). The
# interpreter: Debian's, where python3-matplotlib installs, unless there is
# none (a python3 first on PATH, a pyenv shim say, may lack matplotlib);
# GRIST_PYTHON overrides it at run time.
if(EXISTS /usr/bin/python3)
  set(GRIST_PLOT_PYTHON_DEFAULT /usr/bin/python3)
else()
  set(GRIST_PLOT_PYTHON_DEFAULT python3)
endif()
set(GRIST_PLOT_PYTHON ${GRIST_PLOT_PYTHON_DEFAULT} CACHE STRING "python3 with matplotlib and numpy for grist plot")
# The package: installed beside the binary (bin/../share/grist/python) first, else the source tree.
file(RELATIVE_PATH GRIST_PLOT_INSTALLED_FROM_BIN ${CMAKE_INSTALL_FULL_BINDIR}
     ${CMAKE_INSTALL_FULL_DATADIR}/grist/python)
target_compile_definitions(grist PRIVATE GRIST_PLOT_PYTHON="${GRIST_PLOT_PYTHON}"
                                         GRIST_PLOT_SOURCE_DIR="${PROJECT_SOURCE_DIR}/python"
                                         GRIST_PLOT_INSTALLED_FROM_BIN="${GRIST_PLOT_INSTALLED_FROM_BIN}")

install(TARGETS grist RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/python/grist_plot DESTINATION ${CMAKE_INSTALL_DATADIR}/grist/python
        PATTERN __pycache__ EXCLUDE)
