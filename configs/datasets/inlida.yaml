# Simulated InLiDa-like sequences with Table 7.1's frame counts (4,823 frames over six sequences,
# ~9.5 Hz), people counts and people per frame, and 20 s of background per sequence (thesis
# 7.2.1.1). SIMULATED (the real InLiDa is not available). About 2 GB of PCD.
out: data/inlida
max_frames: 0
background_seconds: 20
seed: 1
