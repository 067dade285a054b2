# core/speech: Chapter 6 - HuRIC corpus reader, command frames (CFR), WER/SER alignment, AcC/AgC
# scoring, the URSUS-style rule parser and its verb-lexicon floor, audio (WAV, resampling, noise),
# the ARPA trigram writer, the pocketsphinx adapter (the only file including pocketsphinx) and
# WordNet 3.0 (wordnet.cpp, the only file including wn.h; Debian wordnet-dev + wordnet-base).
find_package(PkgConfig REQUIRED)
pkg_check_modules(POCKETSPHINX REQUIRED pocketsphinx)
hribench_module(speech DEPS hribench_core_util)
# Debian's pocketsphinx.pc names /usr/include/sphinxbase, which does not exist: keep the
# include folders that do (an imported target would reject the missing one).
set(ps_includes "")
foreach(d ${POCKETSPHINX_INCLUDE_DIRS})
  if(EXISTS ${d})
    list(APPEND ps_includes ${d})
  endif()
endforeach()
target_include_directories(hribench_core_speech SYSTEM PRIVATE ${ps_includes})
target_link_libraries(hribench_core_speech PRIVATE ${POCKETSPHINX_LINK_LIBRARIES})
find_library(WORDNET_LIBRARY NAMES wordnet REQUIRED)
target_link_libraries(hribench_core_speech PRIVATE ${WORDNET_LIBRARY})
