# The Python module `rbhd` (docs/python.md): the oracle's ops called in-process, answers as Python values.
# From the build tree: PYTHONPATH=build/python python3 -c "import rbhd"
pybind11_add_module(rbhd_python MODULE src/module.cpp src/request.cpp src/answer.cpp src/error.cpp)
set_target_properties(rbhd_python PROPERTIES OUTPUT_NAME rbhd LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(rbhd_python PRIVATE rbhd_io)
target_compile_options(rbhd_python PRIVATE ${RBHD_WARNINGS})

# `cmake --install` puts the module in the interpreter's site-packages (sysconfig's platlib, where pip
# installs: /usr/local/lib/python3.11/dist-packages on Debian), relative to the install prefix when it
# lies under it, else in the site-packages of a prefix laid out as Python's own (lib/python3.X/site-packages).
execute_process(COMMAND ${Python_EXECUTABLE} -c "import sysconfig; print(sysconfig.get_path('platlib'))"
                OUTPUT_VARIABLE rbhd_platlib OUTPUT_STRIP_TRAILING_WHITESPACE)
cmake_path(IS_PREFIX CMAKE_INSTALL_PREFIX "${rbhd_platlib}" NORMALIZE rbhd_site_under_prefix)
if(rbhd_site_under_prefix)
  cmake_path(RELATIVE_PATH rbhd_platlib BASE_DIRECTORY ${CMAKE_INSTALL_PREFIX} OUTPUT_VARIABLE rbhd_site)
else()
  set(rbhd_site lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/site-packages)
endif()
set(RBHD_PYTHON_INSTALL_DIR ${rbhd_site} CACHE STRING "Where cmake --install puts the Python module (relative: to the prefix)")
install(TARGETS rbhd_python LIBRARY DESTINATION ${RBHD_PYTHON_INSTALL_DIR})
