# hribench_harness: what every chapter runs on (experiment interface, registry, values, config,
# runner, inputs, Slurm, outputs, report, check, the artifact codec) plus the toy experiment and
# the runner benchmark that exercise it. Depends on core/util and the config/serialisation
# libraries only; no chapter and no other core module.
file(GLOB harness_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
file(GLOB harness_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
list(REMOVE_ITEM harness_srcs ${harness_tests})
add_library(hribench_harness OBJECT ${harness_srcs})
target_link_libraries(hribench_harness PUBLIC hribench_core_util yaml-cpp
                      nlohmann_json::nlohmann_json)
target_compile_definitions(hribench_harness PRIVATE ${HRIBENCH_SOURCE_DIR_DEF})
# The commit only where provenance reads it: a new commit recompiles one file, not the folder.
set_source_files_properties(runner.cpp PROPERTIES COMPILE_DEFINITIONS
  "HRIBENCH_GIT_COMMIT=\"${HRIBENCH_GIT_COMMIT}\";HRIBENCH_VERSION=\"${PROJECT_VERSION}\"")
hribench_target_options(hribench_harness)
foreach(t ${harness_tests})
  get_filename_component(tn ${t} NAME_WE)
  hribench_add_test(${tn} SOURCES ${t} LIBS hribench_harness)
  add_dependencies(${tn} hribench)
endforeach()
