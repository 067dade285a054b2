# Chapter 8 (issue 15): object registration from SBP matches, on the Chapter 5 datasets (it
# reads them through chapter5's dataset-layout binder).
hribench_experiment_folder(chapter8 DEPS hribench_chapter5 hribench_core_registration)
