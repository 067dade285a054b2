# Chapter 3 (place classification): the chapter3 experiment, `hribench data rooms`, the
# `select` command (Algorithm 1) and the chapter3 benchmark.
hribench_experiment_folder(chapter3
  DEPS hribench_core_image hribench_core_learn hribench_core_eval hribench_core_synth
  TEST_LIBS hribench_chapter3 hribench_core_eval hribench_core_synth)
