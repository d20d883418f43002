# Packaging test: install rbhd into a scratch prefix, then configure, build and run a consumer that
# finds it with find_package(rbhd).
set(prefix ${BUILD}/package-test/prefix)
set(consumer ${BUILD}/package-test/consumer)
file(REMOVE_RECURSE ${BUILD}/package-test)
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD} --prefix ${prefix} RESULT_VARIABLE r)
if(r)
  message(FATAL_ERROR "install failed")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -S ${SOURCE}/tests/package -B ${consumer} -DCMAKE_PREFIX_PATH=${prefix}
                RESULT_VARIABLE r)
if(r)
  message(FATAL_ERROR "configuring the consumer failed")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build ${consumer} RESULT_VARIABLE r)
if(r)
  message(FATAL_ERROR "building the consumer failed")
endif()
execute_process(COMMAND ${consumer}/consumer RESULT_VARIABLE r OUTPUT_VARIABLE out)
message(STATUS "${out}")
if(r OR NOT out MATCHES "modes 9")
  message(FATAL_ERROR "the consumer failed: ${out}")
endif()

# The Python module, where `cmake --install` put it (python/CMakeLists.txt), imported from there.
if(PYTHON)
  execute_process(COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${prefix}/${PYTHON_DIR} ${PYTHON} -c
                  "import rbhd; print(rbhd.__file__); print('modes', rbhd.Model('${SOURCE}/examples/models/chapter.json').modes()['count'])"
                  RESULT_VARIABLE r OUTPUT_VARIABLE out ERROR_VARIABLE err)
  message(STATUS "${out}")
  if(r OR NOT out MATCHES "^${prefix}/.*modes 9")
    message(FATAL_ERROR "the installed Python module failed: ${out}${err}")
  endif()
endif()
