# Chapter 7 (thesis 7.2.1): people detection and tracking on the SIMULATED InLiDa-like sequences
# with Table 7.1's frame counts (hribench data inlida --config configs/datasets/inlida.yaml).
# Every sequence x tracker (thesis nearest neighbour, Kalman baseline) x clustering (thesis
# ground plane, 3D ablation).
experiment: chapter7
description: "People detection and tracking on simulated VLP-16 sequences (Table 7.1 counts)"
dataset:
  root: data/inlida
params:
  background_frames: 20
sweep:
  dataset.sequence: [1, 2, 3, 4, 5, 6]
  params.tracker: [nn, kalman]
  params.clustering: [ground2d, 3d]
outputs:
  title: "Chapter 7: people detection and tracking, SIMULATED VLP-16 sequences"
