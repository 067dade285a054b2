# Full profile of chapter3: the synthetic sequences at exactly the frame counts of Table 2.1
# (7,112 training frames, 2,445 test1 + 4,023 test2; 13,580 in all), the thesis's parameters.
#   hribench data rooms --config configs/datasets/imageclef2012-synth-full.yaml
#   hribench run configs/chapter3-full.yaml
# Memory: the 42 descriptors' chi2 matrices are streamed (one descriptor at a time, 386 MB as
# float each); the ch3_dist stage cache holds all of them on disk (16 GB; 19 GB cache in all).
# Measured 2026-12-24 on the idle 2 cores, one uninterrupted run: 43 min (55 min for `make
# reproduce-chapter3 PROFILE=full` with the data generation), peak RSS 4.8 GB; per-stage costs in
# docs/chapter3.md. Follow it: tail -f results/runs/chapter3-full/latest/logs/*.log
experiment: chapter3
dataset:
  root: data/imageclef2012-synth-full
outputs:
  title: "Chapter 3.1 (full profile: Table 2.1 frame counts)"
