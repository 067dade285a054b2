# Chapter 6, CI profile: the first 25 used commands of each corpus (same training sets as the
# default profile), the three NLU systems. Runs in a few seconds.
defaults: [chapter6]
description: "Speech understanding (small profile: 25 commands per corpus)"
dataset:
  max_utterances: 25
params:
  timing_repeats: 2
outputs:
  title: "Chapter 6: speech understanding (small profile)"
