# CI profile of configs/datasets/tabletop.yaml: 4 decimated models, 4 scenes, 640x480 Kinect views.
defaults: [tabletop]
models: [bunny00, armadillo, ChineseDragon-10kv, lion]
out: data/tabletop-small
max_model_vertices: 2500
scenes: 4
