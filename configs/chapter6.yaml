# Chapter 6 (thesis 6.3): speech understanding of robot commands on HuRIC 2.1 (vendored in
# third_party/huric/), the subsets standing in for the thesis's corpora RC, GG, S4R. Gold
# transcriptions through our URSUS-style rule parser, the verb-lexicon floor and our
# averaged-perceptron BIO tagger (a learned baseline, not LU4R); the parser's
# lexicons are estimated leave-one-subset-out. Tables 6.1 and 6.3 beside the thesis's.
experiment: chapter6
description: "Speech understanding: HuRIC commands -> command frames, AcC/AgC (Tables 6.1, 6.3)"
dataset:
  root: third_party/huric/en
params:
  asr: gold
  timing_repeats: 20
sweep:
  dataset.corpus: [RC, GG, S4R]
  params.nlu: [ursus, floor, bio]
outputs:
  title: "Chapter 6: speech understanding (HuRIC 2.1, gold transcriptions)"
