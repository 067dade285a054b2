# Simulated InLiDa-like sequences, small profile (CI): Table 7.1's six sequences, rates, people
# and people per frame, 60 frames each and 1 s of background. SIMULATED (the real InLiDa is not
# available): `hribench data inlida --config configs/datasets/inlida-small.yaml`.
out: data/inlida-small
max_frames: 60
background_seconds: 1
seed: 1
