# Chapter 8 (thesis 8.2.2.2, 8.3; issue 15) on SYNTHETIC tabletop scenes (hribench data tabletop
# --config configs/datasets/tabletop.yaml): the object's view cut out of the whole Kinect scene by
# the tabletop segmentation around a prediction 0.1 m off the true position (params.view =
# segmented), beside the oracle view (the object's own points) on the same scenes.
experiment: chapter8
description: "Object registration on tabletop scenes: segmented vs oracle view"
dataset:
  root: data/tabletop
  name: tabletop
  noise_mr: 0
params:
  scale: 10
  prior_offset_m: 0.1
sweep:
  params.view: [oracle, segmented]
  params.method: [sbp_ransac, fpfh_ransac, shot_ransac, fpfh_prerejective]
  params.refine: [none, icp, ceres]
outputs:
  title: "Chapter 8: object registration on tabletop scenes"
