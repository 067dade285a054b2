# experiments/: the harness at the bottom, one folder per chapter above it, the CLI on top.
#   harness/        hribench_harness: experiment interface, registry, values, config, runner
#                   (plan, cache, local execution), Slurm, outputs (tables, plots), report, check.
#                   Depends on core/util, yaml-cpp and nlohmann-json only.
#   chapterN/       hribench_chapterN: the chapter's experiment, its data generator, its benchmark
#                   and its tests.
#   cli/main.cpp    the hribench executable.
# Every library here is an OBJECT library linked straight into the executable, because
# experiments, data commands and benchmarks register themselves from static initialisers
# (a static archive would drop them). OBJECT files reach only the targets that link them
# directly, so hribench lists every folder's library below.

# hribench_experiment_folder(NAME DEPS libs... [TEST_LIBS libs...]): OBJECT library
# hribench_NAME from every *.cpp of the calling folder except *_test.cpp; one ctest per
# *_test.cpp, linked with the harness and TEST_LIBS, built after the executable (the end-to-end
# tests run it).
function(hribench_experiment_folder name)
  cmake_parse_arguments(F "" "" "DEPS;TEST_LIBS" ${ARGN})
  file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
  file(GLOB tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
  if(tests)
    list(REMOVE_ITEM srcs ${tests})
  endif()
  add_library(hribench_${name} OBJECT ${srcs})
  target_link_libraries(hribench_${name} PUBLIC hribench_harness ${F_DEPS})
  hribench_target_options(hribench_${name})
  target_link_libraries(hribench PRIVATE hribench_${name})
  foreach(t ${tests})
    get_filename_component(tn ${t} NAME_WE)
    hribench_add_test(${tn} SOURCES ${t} LIBS hribench_harness ${F_TEST_LIBS})
    add_dependencies(${tn} hribench)
  endforeach()
endfunction()

add_executable(hribench cli/main.cpp)
set_target_properties(hribench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
hribench_target_options(hribench)

add_subdirectory(harness)
target_link_libraries(hribench PRIVATE hribench_harness)
add_subdirectory(chapter3)
add_subdirectory(chapter4)
add_subdirectory(chapter3_3dsp)
add_subdirectory(chapter5)
add_subdirectory(chapter6)
add_subdirectory(chapter7)
add_subdirectory(chapter8)

# The installed binary, run from an empty folder (scripts/install-test.sh).
add_test(NAME install_test COMMAND bash ${CMAKE_SOURCE_DIR}/scripts/install-test.sh
         ${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR})
set_tests_properties(install_test PROPERTIES TIMEOUT 600)

# clang-format on every C++ file (scripts/format-pending.txt lists the ones still to format).
add_test(NAME format_check COMMAND bash ${CMAKE_SOURCE_DIR}/scripts/format-check.sh
         ${CMAKE_SOURCE_DIR})
