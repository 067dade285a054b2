# Chapter 8 (issue 15): object registration from SBP matches. Its own OBJECT library (so its
# self-registration is linked in) on top of the harness (hribench_experiments) and
# core/registration.
file(GLOB ch8_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
file(GLOB ch8_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
if(ch8_tests)
  list(REMOVE_ITEM ch8_srcs ${ch8_tests})
endif()
add_library(hribench_chapter8 OBJECT ${ch8_srcs})
target_link_libraries(hribench_chapter8 PUBLIC hribench_experiments hribench_core_registration)
hribench_target_options(hribench_chapter8)
foreach(t ${ch8_tests})
  get_filename_component(tn ${t} NAME_WE)
  hribench_add_test(${tn} SOURCES ${t} LIBS hribench_experiments)
  add_dependencies(${tn} hribench)
endforeach()
