# An outside project, as a user writes it: find the installed package and link its target.
cmake_minimum_required(VERSION 3.16)
project(pcl_frontier_consumer C CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(pcl_frontier REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE pcl_frontier::pcl_frontier)
