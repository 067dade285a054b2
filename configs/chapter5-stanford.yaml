# Chapter 5 (thesis 5.1) descriptors and detectors on REAL range scans (issue 12): Stanford dragon
# scan pairs (configs/datasets/stanford-dragon.yaml; not shipped, see there).
#   hribench run configs/chapter5-stanford.yaml dataset.root=/path/to/dragon_side
# The same protocol as the synthetic datasets (5.1.4.2); tests/reference/pcl_scan_pairs.cpp is an
# independent PCL program of the descriptor protocol (make compare-real-scans prints both).
experiment: chapter5
description: "SBP vs SHOT, FPFH, SI and ISS3D, Harris3D on real Stanford scan pairs"
defaults: [datasets/stanford-dragon]
params:
  sbp:
    rule: N30
  desc:
    points: 1000
sweep:
  params.scale: [10, 15, 20]
  params.method: [det_sbp, det_iss, det_harris, desc_sbp, desc_shot, desc_fpfh, desc_si]
outputs:
  title: "Chapter 5 on real Stanford range scans (dragon, 24-degree pairs)"
