# Stanford 3D Scanning Repository range scans as a Chapter 5 dataset (issue 12): the dragon "side"
# scans (15 Cyberware range images 24 degrees apart, dragonSideRight_<deg>.ply, and
# dragonSideRight.conf). Not shipped (their terms do not allow redistribution): put a copy under
# data/stanford-scans/dragon_side (a symlink works) or pass dataset.root=/path/to/dragon_side.
# An experiment-config fragment, merged with `defaults:` (configs/chapter5-stanford.yaml).
#
# Measured on the data (docs/datasets.md, tests/reference/pcl_scan_pairs.cpp):
#  - poses: p_common = R(q)^T p_scan + t (median scan-to-scan distance of the 24-degree pairs
#    0.34-0.57 mm; with R(q): 11-25 mm);
#  - sensor: far along +z of each scan's frame; normals oriented towards it agree at 99.8-100% of
#    the ground-truth correspondences of the 24-degree pairs and point out of the object.
dataset:
  root: data/stanford-scans/dragon_side
  name: Stanford Dragon Scans
  layout:
    mode: stanford
    conf: dragonSideRight.conf
    # Each scan is the scene of its best-overlapping other scan (partners: 1), if the measured
    # overlap is at least min_pair_overlap: on the dragon that is a 24-degree neighbour for
    # every scan (15 pairs).
    partners: 1
    min_pair_overlap: 0.3
    pose_convention: transposed
    # Scans have no faces: mr is the mean nearest-neighbour distance (about 0.58 mm).
    resolution: mean_nn_distance
    noise_mr: 0
