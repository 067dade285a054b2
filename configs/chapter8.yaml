# Chapter 8 (thesis 8.2.2, issue 15): registration of every model instance of the Chapter 5
# Random Views scenes (hribench data tombari --config configs/datasets/tombari.yaml), oracle
# segmentation (the scene points within 2 mr of the placed model: the thesis's segmented
# cluster), two noise levels, every method x refinement.
experiment: chapter8
description: "Object registration from SBP matches vs PCL FPFH/SHOT pipelines"
dataset:
  root: data/tombari/random_views
params:
  scale: 10
sweep:
  dataset.noise_mr: [0.1, 0.3]
  params.method: [sbp_ransac, fpfh_ransac, shot_ransac, fpfh_prerejective]
  params.refine: [none, icp, ceres]
outputs:
  title: "Chapter 8: object registration on Random Views"
