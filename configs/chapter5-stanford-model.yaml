# Chapter 5 descriptors on REAL range scans in the Random Views protocol (issue 12): each held-out
# Stanford dragon scan (a partial view) against a model merged from the OTHER 14 scans, as the
# thesis's Random Views match a view against a full model; configs/chapter5-stanford.yaml matches
# a view against another view instead. Not shipped (the scans' terms); build the folders with
#   hribench data stanford-model /path/to/dragon_side/dragonSideRight.conf data/stanford-dragon-model
# (or `make compare-real-scans STANFORD=DIR`, which does it) and run
#   hribench run configs/chapter5-stanford-model.yaml
experiment: chapter5
description: "SHOT, FPFH, SI and SBP: real dragon scans against a model merged from the other scans"
defaults: [datasets/stanford-dragon]
dataset:
  root: data/stanford-dragon-model/dragonSideRight_0
  name: Stanford Dragon, scan vs merged model
  layout:
    conf: scan.conf
    reconstruction: model.pcd
params:
  sbp:
    rule: N30
  desc:
    points: 1000
sweep:
  dataset.root: [data/stanford-dragon-model/dragonSideRight_0,
                 data/stanford-dragon-model/dragonSideRight_168,
                 data/stanford-dragon-model/dragonSideRight_336]
  params.scale: [10, 15]
  params.method: [desc_sbp, desc_shot, desc_fpfh, desc_si]
outputs:
  title: "Chapter 5 on real Stanford range scans: scan vs merged model (the Random Views protocol)"
