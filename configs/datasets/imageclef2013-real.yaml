# A copy of the REAL RobotVision@ImageCLEF 2013 dataset (imageclef.org/2013/robot; thesis 2.1.3.1,
# Table 2.2): RGB images and organised 640x480 XYZRGB point clouds. A dataset fragment for
#   hribench data imageclef-inspect --config configs/datasets/imageclef2013-real.yaml dataset.root=/data/rv2013
# ASSUMED, not verified against a real copy: the folder and file names below (those of hribench's
# own 2013 layout). Room names are the real ones (Table 2.2, "VisioConference").
dataset:
  # root: /data/rv2013
  edition: "2013"
  training: [training1, training2]   # sequence folders ({seq} below)
  tests: [test]
  layout:
    visual: "{seq}/rgb/rgb_{n}.jpg"
    depth: ""
    raw_depth: ""
    cloud: "{seq}/pcd/cloud_{n}.pcd"
    labels: "{seq}/{seq}.txt"
    digits: 5
