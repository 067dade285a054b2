# Chapter 6 (speech understanding): the chapter6 experiment as its own OBJECT library, linked
# straight into the hribench executable so its registration is kept.
add_library(hribench_chapter6 OBJECT chapter6.cpp data_speech.cpp)
target_link_libraries(hribench_chapter6 PUBLIC hribench_experiments hribench_core_speech)
hribench_target_options(hribench_chapter6)
target_link_libraries(hribench PRIVATE hribench_chapter6)

hribench_add_test(chapter6_test SOURCES chapter6_test.cpp LIBS hribench_core_util)
add_dependencies(chapter6_test hribench)
