# Chapter 7 (issue 17): people detection and tracking on simulated VLP-16 scans. `hribench data
# inlida` (the generator) and the `chapter7` experiment, linked into the hribench executable.
file(GLOB ch7_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
file(GLOB ch7_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
if(ch7_tests)
  list(REMOVE_ITEM ch7_srcs ${ch7_tests})
endif()
add_library(hribench_chapter7 OBJECT ${ch7_srcs})
target_link_libraries(hribench_chapter7 PUBLIC hribench_experiments hribench_core_people
                      hribench_core_synth hribench_core_cloud)
hribench_target_options(hribench_chapter7)
target_link_libraries(hribench PRIVATE hribench_chapter7)

foreach(t ${ch7_tests})
  get_filename_component(tn ${t} NAME_WE)
  hribench_add_test(${tn} SOURCES ${t} LIBS hribench_experiments hribench_core_people
                    hribench_core_synth)
  add_dependencies(${tn} hribench)
endforeach()
