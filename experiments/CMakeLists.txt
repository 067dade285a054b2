# hribench_experiments: runner, config, outputs, and one .cpp per experiment / data command /
# benchmark (each registers itself). An OBJECT library so every registration is linked in.
file(GLOB exp_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
file(GLOB exp_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
if(exp_tests)
  list(REMOVE_ITEM exp_srcs ${exp_tests})
endif()
add_library(hribench_experiments OBJECT ${exp_srcs})
target_link_libraries(hribench_experiments PUBLIC
  hribench_core_util hribench_core_cloud hribench_core_synth hribench_core_image
  hribench_core_learn hribench_core_eval hribench_core_features3d hribench_core_keypoints3d
  yaml-cpp nlohmann_json::nlohmann_json)
target_compile_definitions(hribench_experiments PUBLIC ${HRIBENCH_SOURCE_DIR_DEF})
# The commit only where provenance reads it: a new commit recompiles one file, not the folder.
set_source_files_properties(runner.cpp PROPERTIES COMPILE_DEFINITIONS
  "HRIBENCH_GIT_COMMIT=\"${HRIBENCH_GIT_COMMIT}\";HRIBENCH_VERSION=\"${PROJECT_VERSION}\"")
hribench_target_options(hribench_experiments)

add_subdirectory(chapter8)

add_executable(hribench cli/main.cpp)
target_link_libraries(hribench PRIVATE hribench_experiments hribench_chapter8)
set_target_properties(hribench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
hribench_target_options(hribench)

foreach(t ${exp_tests})
  get_filename_component(tn ${t} NAME_WE)
  hribench_add_test(${tn} SOURCES ${t} LIBS hribench_experiments)
  add_dependencies(${tn} hribench)
endforeach()
add_subdirectory(chapter6)

# Chapters in their own folders (each an OBJECT library linked into hribench, so its
# registrations are linked in).
add_subdirectory(chapter7)
