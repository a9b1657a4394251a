# Installs the build into a scratch prefix, then runs what a user runs from there, with no
# LD_LIBRARY_PATH: the installed tools, an outside project that uses the core (configured with
# OctoMap out of reach) and, when the sim library was built, one that uses pcl_frontier::sim.
# Called by ctest with BUILD_DIR, SOURCE_DIR, WORK_DIR, BUILD_TYPE and WITH_SIM.
file(REMOVE_RECURSE ${WORK_DIR})
set(prefix ${WORK_DIR}/prefix)
unset(ENV{LD_LIBRARY_PATH})
function(run_step)
  execute_process(COMMAND ${ARGV} RESULT_VARIABLE result OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT result EQUAL 0)
    message(FATAL_ERROR "Step failed (${result}): ${ARGV}\n${out}\n${err}")
  endif()
endfunction()
run_step(${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})
if(NOT EXISTS ${prefix}/share/doc/pcl_frontier/LICENSE)
  message(FATAL_ERROR "cmake --install did not install the LICENSE")
endif()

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

# The installed tools run from the prefix as they are.
run_step(${prefix}/bin/pcl_frontier_detect --help)
run_step(${prefix}/bin/pcl_frontier_goals --help)

# The core alone: configured while find_package(octomap) is disabled.
run_step(${CMAKE_COMMAND} -S ${SOURCE_DIR} -B ${WORK_DIR}/build_core -DCMAKE_PREFIX_PATH=${prefix}
         -DCMAKE_BUILD_TYPE=${BUILD_TYPE} -DCMAKE_DISABLE_FIND_PACKAGE_octomap=ON ${extra})
run_step(${CMAKE_COMMAND} --build ${WORK_DIR}/build_core)
run_step(${WORK_DIR}/build_core/consumer)

if(WITH_SIM)
  run_step(${CMAKE_COMMAND} -S ${SOURCE_DIR} -B ${WORK_DIR}/build_sim -DCMAKE_PREFIX_PATH=${prefix}
           -DCMAKE_BUILD_TYPE=${BUILD_TYPE} -DCONSUMER_SIM=ON ${extra})
  run_step(${CMAKE_COMMAND} --build ${WORK_DIR}/build_sim)
  run_step(${WORK_DIR}/build_sim/consumer_sim)
  run_step(${prefix}/bin/pcl_frontier_explore_sim --help)
  # The installed pcl_frontier_eval finds its installed plotting script, not the source tree's.
  execute_process(COMMAND ${prefix}/bin/pcl_frontier_eval --help RESULT_VARIABLE result
                  OUTPUT_VARIABLE out ERROR_VARIABLE err)
  file(REAL_PATH ${prefix}/share/pcl_frontier/plot_eval.py script)
  string(FIND "${out}" "${script}" position)
  if(NOT result EQUAL 0 OR position LESS 0)
    message(FATAL_ERROR "The installed pcl_frontier_eval does not name the installed plotting "
                        "script (${result}):\n${out}\n${err}")
  endif()
endif()
message(STATUS "The installed tools and the consumer projects ran from the prefix.")
