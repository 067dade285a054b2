# Chapter 8 (thesis 8.2.2.2, 8.3; issue 15), CI profile of the segmented view: registration of
# every model instance of the SYNTHETIC tabletop scenes (hribench data tabletop --config
# configs/datasets/tabletop-small.yaml), the object's view cut out of the whole Kinect scene by
# the tabletop segmentation around a prediction 0.1 m off the true position, beside the oracle
# view (the object's own points) on the same scenes.
experiment: chapter8
description: "Object registration on tabletop scenes: segmented vs oracle view (small profile)"
dataset:
  root: data/tabletop-small
  name: tabletop-small
  noise_mr: 0
params:
  scale: 10
  prior_offset_m: 0.1
  keypoints:
    max: 400
sweep:
  params.view: [oracle, segmented]
  params.method: [sbp_ransac, fpfh_ransac]
  params.refine: [none, ceres]
outputs:
  title: "Chapter 8: object registration on tabletop scenes (small profile)"
