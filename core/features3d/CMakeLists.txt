# PCL is private to the adapter translation units pcl_*.cpp (the only files that include it);
# the SBP descriptor and the voxel index are plain Eigen.
find_package(PCL 1.13 REQUIRED COMPONENTS common kdtree search features keypoints surface)
hribench_module(features3d DEPS hribench_core_cloud PRIVATE_DEPS ${PCL_LIBRARIES})
target_include_directories(hribench_core_features3d SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_compile_definitions(hribench_core_features3d PRIVATE ${PCL_DEFINITIONS})
