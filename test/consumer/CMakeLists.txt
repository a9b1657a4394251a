# An outside project, as a user writes it: find the installed package and link its targets.
# With CONSUMER_SIM it also asks for the component sim (and so OctoMap); without it, the core
# alone must be found and linked with OctoMap out of reach (check_consumer.cmake disables it).
cmake_minimum_required(VERSION 3.16)
project(pcl_frontier_consumer C CXX)
set(CMAKE_CXX_STANDARD 17)
option(CONSUMER_SIM "Also use pcl_frontier::sim" OFF)
if(CONSUMER_SIM)
  find_package(pcl_frontier REQUIRED COMPONENTS sim)
  add_executable(consumer_sim main_sim.cpp)
  target_link_libraries(consumer_sim PRIVATE pcl_frontier::sim)
else()
  find_package(pcl_frontier REQUIRED)
endif()
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE pcl_frontier::pcl_frontier)
