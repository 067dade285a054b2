# Independent reference computations (issue 12): programs that use only PCL, Eigen and the
# standard library - never core/ or experiments/ - to check the harness's numbers.
find_package(PCL 1.13 REQUIRED COMPONENTS common io kdtree search features)

# pcl_scan_pairs_reference: Chapter 5 descriptor matching (SHOT, FPFH, SI) on Stanford range-scan
# pairs (.conf + range-grid PLY), the same protocol as the harness, written independently.
add_executable(pcl_scan_pairs_reference pcl_scan_pairs.cpp)
target_include_directories(pcl_scan_pairs_reference SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_compile_definitions(pcl_scan_pairs_reference PRIVATE ${PCL_DEFINITIONS})
target_link_libraries(pcl_scan_pairs_reference PRIVATE ${PCL_LIBRARIES} Eigen3::Eigen)
set_target_properties(pcl_scan_pairs_reference PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
hribench_target_options(pcl_scan_pairs_reference)

# Its test writes a synthetic scan pair in the Stanford format and runs the program on it (Catch2
# and the standard library only; the program's path comes in as a definition).
hribench_add_test(pcl_scan_pairs_reference_test SOURCES pcl_scan_pairs_test.cpp)
target_compile_definitions(pcl_scan_pairs_reference_test PRIVATE
  PCL_SCAN_PAIRS_BIN="$<TARGET_FILE:pcl_scan_pairs_reference>")
add_dependencies(pcl_scan_pairs_reference_test pcl_scan_pairs_reference)
