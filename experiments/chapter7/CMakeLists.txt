# Chapter 7 (issue 17): people detection and tracking on simulated VLP-16 scans. `hribench data
# inlida` (the generator) and the `chapter7` experiment.
hribench_experiment_folder(chapter7
  DEPS hribench_core_people hribench_core_synth hribench_core_cloud hribench_core_hri
  TEST_LIBS hribench_core_people hribench_core_synth)
