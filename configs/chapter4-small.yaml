# Chapter 4 (thesis 4.1-4.3), CI profile: semantic maps and lifelong localisation on the SYNTHETIC
# home, every segmenter x labeller, on 6 frames spread over the 531-frame tour (dataset.frame_step
# 96) at 320x240 (dataset.image_scale 0.5), and again after objects were moved/removed. The
# processed frames are 32 s apart, so the short-term window is widened to 100 s and k lowered to 2
# (the thesis's 2 s and 3 are the defaults and chapter4.yaml's). The labeller trains on one other
# home (segment crops of 30 frames of its tour, one labeller per segmenter). About five minutes
# on two cores from an empty cache.
experiment: chapter4
description: "Semantic maps and lifelong localisation on a synthetic home (small profile)"
dataset:
  frames: 531
  frame_step: 96
  image_scale: 0.5
params:
  subimage: {min_side: 16}
  lifelong: {tau: 100.0, k: 2}
  search: {trials: 12}
  train: {homes: [101], per_object: 3, background: 6}
  bow: {dictionary: 40}
sweep:
  params.segmenter: [sliding_window, detector, cpc, region_growing]
  params.labeller: [bow_svm, oracle]
outputs:
  title: "Chapter 4: semantic maps and lifelong localisation, SYNTHETIC home (small profile)"
