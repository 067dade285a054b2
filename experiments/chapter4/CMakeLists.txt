# Chapter 4 (issue 18): 3D semantic maps, the segmentation comparison (Table 4.2) and lifelong
# object localisation on the synthetic home of core/synth (home.h).
hribench_experiment_folder(chapter4
  DEPS hribench_core_semantic hribench_core_synth hribench_core_image hribench_core_cloud
  TEST_LIBS hribench_chapter4 hribench_core_semantic hribench_core_synth)
