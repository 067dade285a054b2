# Chapter 4 (thesis 4.1-4.3): 3D semantic maps (Eq. 4.3 beside log-odds and counting), the
# segmentation comparison (Table 4.2) and lifelong object localisation (Eqs. 4.4-4.8, passive and
# active search) on the SYNTHETIC home: the 531-frame tour at 640x480, every frame, then a second
# tour after objects were moved/removed. Every segmenter (sliding window, region growing, CPC, the
# detector STAND-IN for YOLO) x labeller (dense SIFT + pyramid + exp-chi2 SVM; the oracle UPPER
# BOUND). Region growing costs ~10 s per frame here (2 tours x 531 frames): hours on two cores.
experiment: chapter4
description: "Semantic maps and lifelong localisation on a synthetic home (531-frame tour)"
sweep:
  params.segmenter: [sliding_window, detector, cpc, region_growing]
  params.labeller: [bow_svm, oracle]
outputs:
  title: "Chapter 4: semantic maps and lifelong localisation, SYNTHETIC home"
