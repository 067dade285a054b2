# Tombari-style 3D keypoint benchmark, default profile (issue 3; thesis 2.1.3.2, 5.1.4):
# 6 CGAL scans, Retrieval 18 scenes, Random Views 12 placements x 3 views = 36 views, each at the
# noise levels below, plus the same views through the Kinect-like profile.
#   hribench data tombari --config configs/datasets/tombari.yaml
meshes_dir: data/meshes
models: [bunny00, armadillo, ChineseDragon-10kv, man, lion, camel]
out: data/tombari
datasets: [retrieval, random_views, kinect]
model_diagonal: 0.2          # m
# Scans decimated to at most 10,000 vertices: the models' mesh resolution (mean edge about
# 2.2 mm at a 0.2 m diagonal) then matches that of the 640x480 views (about 2.5 mm; with the
# full scans the views were 1.5x coarser than the models), and make reproduce-chapter5 stays in
# its 20-minute budget. The full profile (tombari-full.yaml) keeps the full scans.
max_model_vertices: 10000
# Calibrated against real range scans (issue 12, docs/datasets.md "Synthetic vs real"): the Random
# Views and Kinect model files are even samples of the mesh surfaces at 0.45 of the mesh's mean
# edge (about 0.95 mm, like a model merged from scans; the datasets' mr is the samples' mean NN
# distance) instead of the decimated meshes' vertices, and the Random Views are rendered at 2x the
# 640x480 camera (1280x960, same field of view), so that a view holds 20,000-60,000 points like a
# real range scan. With the meshes' vertices and 640x480 views, SHOT/FPFH matched 10-20x worse
# than on real scan pairs.
model_sample_spacing_mr: 0.45
resolution_method: mean_edge_length
noise_levels_mr: [0.1, 0.3, 0.5]
retrieval:
  scenes_per_model: 3
random_views:
  supersample: 2
  scenes: 12
  views_per_scene: 3
  min_models: 3
  max_models: 6
previews: 4
seed: 1
