# Full profile: all ten unpacked scans, more scenes and views than the real benchmark.
defaults: [tombari]
models: [bunny00, armadillo, ChineseDragon-10kv, man, lion, camel, elephant, cow, bull, dino]
out: data/tombari-full
max_model_vertices: 0        # full scans (bunny00 37,706 vertices)
retrieval:
  scenes_per_model: 6
random_views:
  scenes: 40
  views_per_scene: 3
previews: 12
# Surface samples of about 1 mm like the default profile (the full meshes' mr is finer than the
# decimated ones', so 0.45 of it would be about 0.6 mm); not yet run at this setting.
model_sample_spacing_mr: 0.8
