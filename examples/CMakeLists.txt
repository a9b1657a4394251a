# The command-line tools share option parsing and safe PCD I/O.
add_library(pcl_frontier_cli STATIC cli_common.cpp pcd_reader.cpp)
target_link_libraries(pcl_frontier_cli PUBLIC pcl_frontier)
target_include_directories(pcl_frontier_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
set_target_properties(pcl_frontier_cli PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_executable(pcl_frontier_detect pcl_frontier_detect.cpp)
target_link_libraries(pcl_frontier_detect PRIVATE pcl_frontier_cli)

add_executable(pcl_frontier_demo pcl_frontier_demo.cpp)
target_link_libraries(pcl_frontier_demo PRIVATE pcl_frontier_cli pcl_frontier_sim)

# The chapter 3 study (ROC, AUC, Youden's J on the synthetic shapes); plots via scripts/plot_eval.py.
add_executable(pcl_frontier_eval pcl_frontier_eval.cpp)
target_link_libraries(pcl_frontier_eval PRIVATE pcl_frontier_cli pcl_frontier_sim)
target_compile_definitions(pcl_frontier_eval PRIVATE
  PCL_FRONTIER_PLOT_EVAL_SCRIPT="${PROJECT_SOURCE_DIR}/scripts/plot_eval.py")
# Installed, it finds the script in share/pcl_frontier beside its bin folder.
install(TARGETS pcl_frontier_eval RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(PROGRAMS ${PROJECT_SOURCE_DIR}/scripts/plot_eval.py
        DESTINATION ${CMAKE_INSTALL_DATADIR}/pcl_frontier)

# Exploration goals: detection, filtering, clustering and ranking (doc/goals.md).
add_executable(pcl_frontier_goals pcl_frontier_goals.cpp)
target_link_libraries(pcl_frontier_goals PRIVATE pcl_frontier_cli)
install(TARGETS pcl_frontier_goals RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

add_executable(planner_loop planner_loop.cpp)
target_link_libraries(planner_loop PRIVATE pcl_frontier_cli pcl_frontier_sim)

# The chapter 4 chain in a simulated underground, beside OctoMap (doc/underground.md).
add_executable(pcl_frontier_explore_sim pcl_frontier_explore_sim.cpp)
target_link_libraries(pcl_frontier_explore_sim PRIVATE pcl_frontier_cli pcl_frontier_sim)
install(TARGETS pcl_frontier_explore_sim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

install(TARGETS pcl_frontier_detect RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
