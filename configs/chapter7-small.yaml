# Chapter 7 (thesis 7.2.1), CI profile: people detection and tracking on the SIMULATED small
# InLiDa-like sequences (hribench data inlida --config configs/datasets/inlida-small.yaml: 60
# frames per sequence). Every sequence x tracker x clustering; well under a minute.
experiment: chapter7
description: "People detection and tracking on simulated VLP-16 sequences (small profile)"
dataset:
  root: data/inlida-small
params:
  background_frames: 9
sweep:
  dataset.sequence: [1, 2, 3, 4, 5, 6]
  params.tracker: [nn, kalman]
  params.clustering: [ground2d, 3d]
outputs:
  title: "Chapter 7: people detection and tracking, SIMULATED VLP-16 sequences (small profile)"
