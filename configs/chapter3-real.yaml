# Thesis section 3.1 on a copy of the REAL RobotVision@ImageCLEF 2012 data (layout keys in
# configs/datasets/imageclef2012-real.yaml; check the copy first):
#   hribench data imageclef-inspect --config configs/datasets/imageclef2012-real.yaml dataset.root=/data/rv2012
#   hribench run configs/chapter3-real.yaml dataset.root=/data/rv2012
experiment: chapter3
defaults: [chapter3, datasets/imageclef2012-real]
dataset:
  root: data/imageclef2012-real   # a symlink to your copy works
outputs:
  title: "Chapter 3.1 on the real RobotVision@ImageCLEF 2012 data"
