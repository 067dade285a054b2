# Object registration (thesis Chapter 8, issue 15): correspondences from descriptor matches, our
# seeded RANSAC + Umeyama, point-to-plane ICP, the acceptance rule (plain Eigen); the Ceres robust
# point-to-plane refinement (ceres_refine.cpp) and PCL's SampleConsensusPrerejective baseline
# (pcl_prerejective.cpp) and the tabletop segmentation of 8.2.2.2 (pcl_tabletop.cpp): the only
# files that include PCL.
find_package(Ceres 2.0 REQUIRED)
find_package(PCL 1.13 REQUIRED COMPONENTS common kdtree search features registration
             segmentation sample_consensus)
hribench_module(registration DEPS hribench_core_eval hribench_core_cloud hribench_core_util
                PRIVATE_DEPS Ceres::ceres ${PCL_LIBRARIES}
                TEST_LIBS hribench_core_features3d hribench_core_keypoints3d)
target_include_directories(hribench_core_registration SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_compile_definitions(hribench_core_registration PRIVATE ${PCL_DEFINITIONS})
# PCL's registration headers instantiate Eigen code that GCC 12 flags with -Warray-bounds (a
# false positive inside Eigen's SSE loads); that file only.
set_source_files_properties(pcl_prerejective.cpp PROPERTIES COMPILE_OPTIONS -Wno-array-bounds)
