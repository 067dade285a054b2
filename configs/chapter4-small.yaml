# Chapter 4 (thesis 4.1-4.3), CI profile: semantic maps and lifelong localisation on the SYNTHETIC
# home, every segmenter x labeller, on 12 frames spread over the 531-frame tour (dataset.frame_step
# 48) at 320x240 (dataset.image_scale 0.5), and again after objects were moved/removed. The
# processed frames are 16 s apart, so the short-term window is widened to 60 s (the thesis's 2 s
# is the default and chapter4.yaml's). The labeller trains on one other home. A few minutes.
experiment: chapter4
description: "Semantic maps and lifelong localisation on a synthetic home (small profile)"
dataset:
  frames: 531
  frame_step: 48
  image_scale: 0.5
params:
  subimage: {min_side: 16}
  lifelong: {tau: 60.0}
  search: {trials: 12}
  train: {homes: [101], per_object: 3, background: 6}
  bow: {dictionary: 40}
sweep:
  params.segmenter: [sliding_window, detector, cpc, region_growing]
  params.labeller: [bow_svm, oracle]
outputs:
  title: "Chapter 4: semantic maps and lifelong localisation, SYNTHETIC home (small profile)"
