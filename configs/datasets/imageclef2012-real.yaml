# A copy of the REAL RobotVision@ImageCLEF 2012 dataset (imageclef.org/2012/robot; thesis 2.1.3.1,
# Table 2.1). Not a generator config: a dataset fragment for
#   hribench data imageclef-inspect --config configs/datasets/imageclef2012-real.yaml dataset.root=/data/rv2012
#   hribench run configs/chapter3-real.yaml dataset.root=/data/rv2012
# Every key is shown at the value hribench's own layout uses (what `hribench data rooms` writes).
# ASSUMED, not verified against a real copy (none was available offline): the folder and file
# names below. The room names are the real ones (the video-conference room is "VisioConference";
# "VideoConference" is accepted as an alias). If your copy differs, change the patterns: a missing
# file fails with the list file, its line and the path that was expected.
dataset:
  # root: /data/rv2012          # the folder holding the sequence folders; required
  training: [training1, training2, training3]   # sequence folders ({seq} below)
  tests: [test1, test2]
  layout:
    visual: "{seq}/visual/rgb_{n}.jpg"       # visual image of frame {n}
    depth: "{seq}/depth/depth_{n}.png"       # colour-coded depth image (the thesis's SIFT input)
    raw_depth: ""                            # the real 2012 release has no 16-bit depth
    labels: "{seq}/{seq}.txt"                # ground truth: "rgb_00001.jpg: Corridor" per line
    digits: 5                                # zero padding of {n}
