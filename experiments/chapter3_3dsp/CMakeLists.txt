# Chapter 3, 3D spatial pyramid (3.4): the chapter3-3dsp experiment.
hribench_experiment_folder(chapter3_3dsp
  DEPS hribench_core_image hribench_core_learn hribench_core_eval hribench_core_cloud
  TEST_LIBS hribench_core_image hribench_core_synth hribench_core_cloud)
