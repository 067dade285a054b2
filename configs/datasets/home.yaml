# `hribench data home --config configs/datasets/home.yaml`: the SYNTHETIC home of Chapter 4 written
# to disk (the chapter4 experiment renders the same frames on the fly and does not need this).
out: data/home
seed: 1
frames: 531
visits: 2
