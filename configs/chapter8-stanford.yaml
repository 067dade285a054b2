# Chapter 8 (issue 15) on REAL range scans: each Stanford dragon scan registered against its
# best-overlapping neighbour 24 degrees apart (configs/datasets/stanford-dragon.yaml; not shipped:
#   hribench run configs/chapter8-stanford.yaml dataset.root=/path/to/dragon_side).
# The view is the whole scan (params.view: scene); residuals are clipped at 5 mr for the
# acceptance rule because the two scans only partly overlap.
experiment: chapter8
description: "Object registration from SBP matches on real Stanford dragon scan pairs"
defaults: [datasets/stanford-dragon]
dataset:
  max_scenes: 3
params:
  view: scene
  scale: 15
  keypoints:
    max: 500
    model_max: 2000
  accept:
    clip_mr: 5
sweep:
  params.method: [sbp_ransac, fpfh_ransac, shot_ransac, fpfh_prerejective]
  params.refine: [none, icp, ceres]
outputs:
  title: "Chapter 8: object registration on real Stanford dragon scan pairs"
