# The Python module pcl_frontier (pybind11): numpy arrays in, numpy arrays out, over the core
# library (and, when it is built, the simulator of pcl_frontier_sim as pcl_frontier.sim).
find_package(pybind11 CONFIG REQUIRED)

pybind11_add_module(pcl_frontier_python
  src/module.cpp
  src/arrays.cpp
  src/detection.cpp
  src/frontier_map.cpp
  src/simulation.cpp)
set_target_properties(pcl_frontier_python PROPERTIES
  OUTPUT_NAME pcl_frontier
  # Importable from the build tree: PYTHONPATH=<build>/python.
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(pcl_frontier_python PRIVATE pcl_frontier)
target_compile_options(pcl_frontier_python PRIVATE -Wall -Wextra)
target_compile_definitions(pcl_frontier_python PRIVATE PCL_FRONTIER_VERSION="${PROJECT_VERSION}")
# The library's headers hold OpenMP pragmas in member templates: compiled with OpenMP here too.
if(OpenMP_CXX_FOUND)
  target_link_libraries(pcl_frontier_python PRIVATE OpenMP::OpenMP_CXX)
endif()
if(PCL_FRONTIER_BUILD_SIM)
  target_link_libraries(pcl_frontier_python PRIVATE pcl_frontier_sim)
  # On the one source that reads it, so that the others compile as in a build without the sim
  # library (scripts/test_core_only.sh reuses their objects).
  set_source_files_properties(src/simulation.cpp PROPERTIES COMPILE_DEFINITIONS
    PCL_FRONTIER_PYTHON_SIM=1)
endif()

# Installed as Debian lays out its Python packages (/usr/lib/python3/dist-packages for the
# prefix /usr); the module finds the installed libraries relative to itself.
set(PCL_FRONTIER_PYTHON_INSTALL_DIR "lib/python3/dist-packages" CACHE STRING
    "Where cmake --install puts the Python module, relative to the prefix")
file(RELATIVE_PATH module_to_libdir /${PCL_FRONTIER_PYTHON_INSTALL_DIR} /${CMAKE_INSTALL_LIBDIR})
set_target_properties(pcl_frontier_python PROPERTIES INSTALL_RPATH "$ORIGIN/${module_to_libdir}")
install(TARGETS pcl_frontier_python LIBRARY DESTINATION ${PCL_FRONTIER_PYTHON_INSTALL_DIR}
  COMPONENT python)

# The C++ side of the Python benchmark (python/bench/bench_python.py): the same library calls
# as pcl_frontier.detect, timed on a PCD file.
if(PCL_FRONTIER_BUILD_BENCHMARKS)
  add_executable(bench_python_detect bench/bench_python_detect.cpp)
  target_link_libraries(bench_python_detect PRIVATE pcl_frontier)
  if(OpenMP_CXX_FOUND)
    target_link_libraries(bench_python_detect PRIVATE OpenMP::OpenMP_CXX)
  endif()
endif()

# The pytest tests (test/python), one ctest each, on the module of the build tree; the CLI
# agreement tests run the built pcl_frontier_detect, the install test installs into a scratch
# prefix and imports the module from there.
if(PCL_FRONTIER_BUILD_TESTS)
  set(python_tests detect goals frontier_map examples install)
  if(PCL_FRONTIER_BUILD_SIM)
    list(APPEND python_tests sim) # pcl_frontier.sim exists only with the sim library
  endif()
  set(python_environment
    PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR}
    PYTHONDONTWRITEBYTECODE=1
    MPLBACKEND=Agg
    PCL_FRONTIER_SOURCE_DIR=${PROJECT_SOURCE_DIR}
    PCL_FRONTIER_BUILD_DIR=${PROJECT_BINARY_DIR}
    PCL_FRONTIER_PYTHON_INSTALL_DIR=${PCL_FRONTIER_PYTHON_INSTALL_DIR}
    CMAKE_COMMAND=${CMAKE_COMMAND})
  if(TARGET pcl_frontier_detect)
    list(APPEND python_environment PCL_FRONTIER_DETECT=$<TARGET_FILE:pcl_frontier_detect>)
  endif()
  foreach(name ${python_tests})
    add_test(NAME python_${name}
      COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider
              ${PROJECT_SOURCE_DIR}/test/python/test_${name}.py
      WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
    set_tests_properties(python_${name} PROPERTIES ENVIRONMENT "${python_environment}" TIMEOUT 600
      LABELS python)
  endforeach()
  # Both install this build tree (and its install_manifest.txt): never at the same time.
  set_tests_properties(python_install PROPERTIES RESOURCE_LOCK build_tree_install
    LABELS "python;install")
endif()
