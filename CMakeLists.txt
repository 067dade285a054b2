cmake_minimum_required(VERSION 3.22)
project(hribench VERSION 0.1.0 LANGUAGES C CXX)

if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
  set(CMAKE_C_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

option(HRIBENCH_WERROR "Treat warnings as errors on hribench's own code" ON)
option(HRIBENCH_FUZZ "Build libFuzzer targets (needs clang)" OFF)

# Warnings apply to our own targets only (third-party headers are included as SYSTEM).
function(hribench_target_options tgt)
  target_compile_options(${tgt} PRIVATE -Wall -Wextra -Wno-unused-parameter)
  if(HRIBENCH_WERROR)
    target_compile_options(${tgt} PRIVATE -Werror)
  endif()
endfunction()

find_package(Threads REQUIRED)
find_package(OpenSSL REQUIRED)  # libcrypto's SHA-256 (core/util/hash.cpp)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json REQUIRED)

include_directories(${CMAKE_SOURCE_DIR})
# Git commit for provenance, read at configure time and refreshed by `make` through the Makefile.
execute_process(COMMAND git rev-parse HEAD WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
                OUTPUT_VARIABLE HRIBENCH_GIT_COMMIT OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
# HRIBENCH_SOURCE_DIR only on the targets that read it (experiments, tests), so the core libraries
# compile to the same objects in any checkout and ccache (base_dir) shares them between worktrees.
set(HRIBENCH_SOURCE_DIR_DEF HRIBENCH_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

enable_testing()
# Catch2 v2 main compiled once and shared by every test executable.
add_library(hribench_catch_main STATIC tests/catch_main.cpp)
target_include_directories(hribench_catch_main SYSTEM PUBLIC /usr/include/catch2)

# hribench_add_test(NAME SOURCES... LIBS ...): one executable and one ctest per test file.
function(hribench_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE hribench_catch_main ${T_LIBS})
  target_compile_definitions(${name} PRIVATE ${HRIBENCH_SOURCE_DIR_DEF})
  hribench_target_options(${name})
  add_test(NAME ${name} COMMAND ${name} WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
  # TIMEOUT: a hang (e.g. a parser looping on a hostile header) fails the test instead of CI.
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "HRIBENCH_BIN=${CMAKE_BINARY_DIR}/hribench"
                                          TIMEOUT 600)
endfunction()

# hribench_module(NAME DEPS libs... [PRIVATE_DEPS libs...]) in a module folder: library
# hribench_core_NAME from every *.cpp of the folder except *_test.cpp, *_fuzz.cpp and *_bench.cpp;
# one test executable + ctest per *_test.cpp, linked against the module.
function(hribench_module name)
  cmake_parse_arguments(M "" "" "DEPS;PRIVATE_DEPS;TEST_LIBS" ${ARGN})
  file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
  file(GLOB tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
  file(GLOB fuzz CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_fuzz.cpp)
  file(GLOB bench CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
  if(tests OR fuzz OR bench)
    list(REMOVE_ITEM srcs ${tests} ${fuzz} ${bench})
  endif()
  set(lib hribench_core_${name})
  if(srcs)
    add_library(${lib} STATIC ${srcs})
    target_link_libraries(${lib} PUBLIC ${M_DEPS} PRIVATE ${M_PRIVATE_DEPS})
    hribench_target_options(${lib})
  else()
    add_library(${lib} INTERFACE)
    target_link_libraries(${lib} INTERFACE ${M_DEPS})
  endif()
  foreach(t ${tests})
    get_filename_component(tn ${t} NAME_WE)
    hribench_add_test(${tn} SOURCES ${t} LIBS ${lib} ${M_TEST_LIBS})
  endforeach()
  if(HRIBENCH_FUZZ)
    foreach(f ${fuzz})
      get_filename_component(fn ${f} NAME_WE)
      add_executable(${fn} ${f})
      target_compile_options(${fn} PRIVATE -fsanitize=fuzzer,address)
      target_link_options(${fn} PRIVATE -fsanitize=fuzzer,address)
      target_link_libraries(${fn} PRIVATE ${lib})
    endforeach()
  endif()
endfunction()

# Modules in dependency order (each folder one target; arrows point down only).
add_subdirectory(core/util)
add_subdirectory(core/cloud)
add_subdirectory(core/synth)
add_subdirectory(core/image)
add_subdirectory(core/learn)
add_subdirectory(core/eval)
add_subdirectory(core/people)
add_subdirectory(core/features3d)
add_subdirectory(core/keypoints3d)
add_subdirectory(core/speech)
add_subdirectory(core/registration)
add_subdirectory(core/semantic)
add_subdirectory(core/hri)
add_subdirectory(experiments)
# Independent reference programs (PCL only, none of core/ or experiments/) and their tests.
add_subdirectory(tests/reference)

# `cmake --install build --prefix P` (or `make install PREFIX=P`): the executable in P/bin and
# what it reads at run time in P/share/hribench (harness/home.h finds it from the executable).
# Run folders and the cache go to the working directory of each run.
install(TARGETS hribench RUNTIME DESTINATION bin)
install(DIRECTORY configs DESTINATION share/hribench)
install(DIRECTORY results/reference DESTINATION share/hribench/results)
install(DIRECTORY third_party DESTINATION share/hribench)
install(FILES README.md DESTINATION share/doc/hribench)
