# People detection and tracking on lidar scans (thesis Chapter 7.2.1) and multi-object tracking
# metrics (CLEAR-MOT, IDF1, HOTA). Plain Eigen/std types only: no PCL, no Embree, no YAML.
hribench_module(people DEPS hribench_core_util Eigen3::Eigen)
