# SYNTHETIC tabletop scenes for Chapter 8's segmented view (thesis 8.2.2.2, issue 15):
# the Chapter 5 meshes and procedural distractors standing on a 0.75 m table (floor, wall behind),
# one 640x480 Kinect view per scene from a robot's head height, scenes in the base frame (z up).
#   hribench data tabletop --config configs/datasets/tabletop.yaml
meshes_dir: data/meshes
models: [bunny00, armadillo, ChineseDragon-10kv, man, lion, camel]
out: data/tabletop
model_diagonal: 0.2
max_model_vertices: 10000
scenes: 12
min_models: 2
max_models: 3
max_distractors: 2
seed: 1
