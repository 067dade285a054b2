# Chapter 5 (SBP descriptor and detector): the chapter5 experiment, the dataset-layout binder
# (shared with Chapter 8), `hribench data tombari`, `hribench data inspect` and the SBP benchmark.
hribench_experiment_folder(chapter5
  DEPS hribench_core_cloud hribench_core_synth hribench_core_eval hribench_core_features3d
       hribench_core_keypoints3d
  TEST_LIBS hribench_chapter5 hribench_core_cloud hribench_core_synth)
