# Chapter 6 (speech understanding): the chapter6 experiment and `hribench data speech`.
hribench_experiment_folder(chapter6 DEPS hribench_core_speech
  TEST_LIBS hribench_chapter6 hribench_core_speech)
