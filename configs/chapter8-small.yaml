# Chapter 8 (thesis 8.2.2, issue 15), CI profile: registration of every model instance of the
# small Tombari-style Random Views scenes (hribench data tombari --config
# configs/datasets/tombari-small.yaml) at 0.1 mr noise, oracle segmentation (the object's points).
experiment: chapter8
description: "Object registration from SBP matches vs PCL FPFH/SHOT pipelines (small profile)"
dataset:
  root: data/tombari-small/random_views
  noise_mr: 0.1
params:
  scale: 10
  keypoints:
    max: 400
sweep:
  params.method: [sbp_ransac, fpfh_ransac, shot_ransac, fpfh_prerejective]
  params.refine: [none, icp, ceres]
outputs:
  title: "Chapter 8: object registration (small profile)"
