# The analysis programs behind doc/real_scans.md. They are built with the tools, so that they
# keep compiling as the library changes, but no test runs them (minutes each; test_hole_sweep runs
# hole_sweep on a small world). The exploration experiment driver explore_sim_autonomous.cpp is
# not a program of its own: it is pcl_frontier_explore_sim --autonomous (tools/CMakeLists.txt).
# From the build:
#   build/tools/analysis/organized_breakdown SCAN   (a PCD file or sim:SEED)
#   build/tools/analysis/cap_variants 4 5 6 7 8     (shapes, then sim:SEEDs)
#   build/tools/analysis/rim_suppression SCAN ...   (shapes, then each scan)
#   build/tools/analysis/angular_gap DEV_SCAN ... --held-out SCAN ...
#   build/tools/analysis/depth_statistics SCAN ...  (PCD files or sim specs)
#   build/tools/analysis/train_frontier_score [--write-weights FILE] SIM_SCENE ... --dev FRAME ...
#   build/tools/analysis/hole_study WORLD SEED PREFIX  (doc/underground.md's hole study;
#     tools/analysis/hole_study_score.py PREFIX scores its files)
#   build/tools/analysis/two_view_breakdown A.pcd B.pcd [MPD [RANGE_MIN RANGE_MAX]]
#   build/tools/analysis/select_default [--threads N] DATA_DIR SIM_SCAN ...  (the default's rule)
#   build/tools/analysis/filter_causes A.pcd B.pcd MPD [RANGE_MIN RANGE_MAX]  (or --rgbd FAMILY SEED,
#     --lidar WORLD SEED: simulated pairs; a trailing --phi PHI or --kappa KAPPA picks one variant row,
#     --preprocess sor|mls applies a PCL step to A first)
#   build/tools/analysis/hole_sweep --scenario WORLD --seed SEED --out FILE.csv [--grid fixed]
#     (doc/underground.md's hole-filter tables: the chains with and without the hole filter and
#     the gap test over T, R and N_h)
foreach(program organized_breakdown cap_variants rim_suppression angular_gap depth_statistics hole_study
    train_frontier_score two_view_breakdown select_default filter_causes hole_sweep)
  add_executable(${program} ${program}.cpp)
  target_link_libraries(${program} PRIVATE pcl_frontier_sim)
  if(OpenMP_CXX_FOUND)
    target_link_libraries(${program} PRIVATE OpenMP::OpenMP_CXX)
  endif()
endforeach()

# filter_causes --preprocess mls runs pcl::MovingLeastSquares, the one program that needs PCL's
# surface module.
find_package(PCL 1.13 REQUIRED COMPONENTS surface)
target_link_libraries(filter_causes PRIVATE ${PCL_SURFACE_LIBRARIES})
