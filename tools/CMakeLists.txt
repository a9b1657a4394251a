# The command-line programs. They share option parsing and the one-line error (cli_common).
add_library(pcl_frontier_cli STATIC cli_common.cpp)
target_link_libraries(pcl_frontier_cli PUBLIC pcl_frontier)
target_include_directories(pcl_frontier_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
set_target_properties(pcl_frontier_cli PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_compile_options(pcl_frontier_cli PRIVATE -Wall -Wextra)
# The library's headers hold OpenMP pragmas in member templates: compiled with OpenMP here too,
# so that they mean the same in the tools as in the library.
if(OpenMP_CXX_FOUND)
  target_link_libraries(pcl_frontier_cli PUBLIC OpenMP::OpenMP_CXX)
endif()

function(pcl_frontier_add_tool name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE pcl_frontier_cli ${ARGN})
  target_compile_options(${name} PRIVATE -Wall -Wextra)
  # The tools on the sim library go into its own package (doc/packaging.md).
  set(component tools)
  if(pcl_frontier_sim IN_LIST ARGN)
    set(component sim_tools)
  endif()
  install(TARGETS ${name} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT ${component})
endfunction()

pcl_frontier_add_tool(pcl_frontier_detect)
# Exploration goals: detection, filtering, clustering and ranking (doc/goals.md).
pcl_frontier_add_tool(pcl_frontier_goals)

if(PCL_FRONTIER_BUILD_SIM)
  # The chapter 3 study (ROC, AUC, Youden's J on the synthetic shapes); plots via plot_eval.py.
  # Its --organized mode (eval_organized.cpp) writes the evaluation library's organized report.
  pcl_frontier_add_tool(pcl_frontier_eval pcl_frontier_sim)
  # Its --pair mode (eval_pair.cpp): the two-view evaluation of doc/real_scans.md.
  target_sources(pcl_frontier_eval PRIVATE eval_organized.cpp eval_pair.cpp)
  target_compile_definitions(pcl_frontier_eval PRIVATE
    PCL_FRONTIER_PLOT_EVAL_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/plot_eval.py")
  # Installed, it finds the script in share/pcl_frontier beside its bin folder.
  install(PROGRAMS plot_eval.py DESTINATION ${CMAKE_INSTALL_DATADIR}/pcl_frontier
    COMPONENT sim_tools)

  # The chapter 4 chain in a simulated underground, beside OctoMap (doc/underground.md).
  pcl_frontier_add_tool(pcl_frontier_explore_sim pcl_frontier_sim)
  # --autonomous: the exploration experiment driver (tools/analysis; its commands are in
  # scripts/run_exploration_experiments.sh).
  target_sources(pcl_frontier_explore_sim PRIVATE analysis/explore_sim_autonomous.cpp)
  # --bag FILE: the scans as a ROS 1 bag, with rosbag's C++ API when ROS is built.
  if(PCL_FRONTIER_BUILD_ROS)
    target_sources(pcl_frontier_explore_sim PRIVATE scan_bag_writer.cpp)
    target_link_libraries(pcl_frontier_explore_sim PRIVATE pcl_frontier_ros::rosbag)
    target_compile_definitions(pcl_frontier_explore_sim PRIVATE PCL_FRONTIER_HAVE_ROSBAG)
  endif()

  add_subdirectory(analysis)
endif()
