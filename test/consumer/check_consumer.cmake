# Installs the build into a scratch prefix, then configures, builds and runs the consumer
# project against it. Called by ctest with BUILD_DIR, SOURCE_DIR, WORK_DIR and BUILD_TYPE.
file(REMOVE_RECURSE ${WORK_DIR})
set(prefix ${WORK_DIR}/prefix)
function(run_step)
  execute_process(COMMAND ${ARGV} RESULT_VARIABLE result OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT result EQUAL 0)
    message(FATAL_ERROR "Step failed (${result}): ${ARGV}\n${out}\n${err}")
  endif()
endfunction()
run_step(${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})
set(extra)
if(C_COMPILER AND CXX_COMPILER)
  list(APPEND extra -DCMAKE_C_COMPILER=${C_COMPILER} -DCMAKE_CXX_COMPILER=${CXX_COMPILER})
endif()
if(SANITIZE) # a sanitized package (PCL_FRONTIER_SANITIZE) links only into a sanitized program
  set(flags "-fsanitize=${SANITIZE} -fno-sanitize-recover=all -fno-omit-frame-pointer")
  # As in the project's own sanitized build (CMakeLists.txt says why): Eigen keeps malloc's
  # alignment, as Debian's PCL does, instead of its own aligned blocks under ASan.
  list(APPEND extra "-DCMAKE_CXX_FLAGS=${flags} -DEIGEN_MALLOC_ALREADY_ALIGNED=1"
       "-DCMAKE_EXE_LINKER_FLAGS=${flags}")
endif()
run_step(${CMAKE_COMMAND} -S ${SOURCE_DIR} -B ${WORK_DIR}/build -DCMAKE_PREFIX_PATH=${prefix}
         -DCMAKE_BUILD_TYPE=${BUILD_TYPE} ${extra})
run_step(${CMAKE_COMMAND} --build ${WORK_DIR}/build)
set(ENV{LD_LIBRARY_PATH} "${prefix}/lib:${prefix}/lib64:$ENV{LD_LIBRARY_PATH}")
run_step(${WORK_DIR}/build/consumer)
# The installed pcl_frontier_eval finds its installed plotting script, not the source tree's.
if(EXISTS ${prefix}/bin/pcl_frontier_eval)
  execute_process(COMMAND ${prefix}/bin/pcl_frontier_eval --help RESULT_VARIABLE result
                  OUTPUT_VARIABLE out ERROR_VARIABLE err)
  file(REAL_PATH ${prefix}/share/pcl_frontier/plot_eval.py script)
  string(FIND "${out}" "${script}" position)
  if(NOT result EQUAL 0 OR position LESS 0)
    message(FATAL_ERROR "The installed pcl_frontier_eval does not name the installed plotting "
                        "script (${result}):\n${out}\n${err}")
  endif()
else()
  message(FATAL_ERROR "cmake --install did not install bin/pcl_frontier_eval")
endif()
message(STATUS "The consumer project built and ran against the installed package.")
