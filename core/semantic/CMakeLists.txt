# 3D semantic maps and lifelong object localisation (thesis Chapter 4, issue 18): the voxel grid with
# Eq. 4.3 and the log-odds / counting baselines (voxel_map), the lifelong sighting lists of Eqs.
# 4.4-4.8 with active search (lifelong), the segmenters of 4.1.2 (segment: sliding window and the
# detector stand-in on plain types; pcl_segment.cpp: PCL region growing and CPC, the only file that
# includes PCL) and the labellers (labeller: dense SIFT + spatial pyramid + exp-chi2 SVM from
# core/image and core/learn, and the seeded-confusion oracle upper bound).
find_package(PCL 1.13 REQUIRED COMPONENTS common kdtree search features segmentation)
hribench_module(semantic DEPS hribench_core_image hribench_core_learn hribench_core_cloud
                hribench_core_util Eigen3::Eigen
                PRIVATE_DEPS ${PCL_LIBRARIES}
                TEST_LIBS hribench_core_synth)
target_include_directories(hribench_core_semantic SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_compile_definitions(hribench_core_semantic PRIVATE ${PCL_DEFINITIONS})
