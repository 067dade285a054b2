# Chapter 6 ASR, CI profile: 5 commands per corpus, one flite voice, clean and 10 dB SNR
# (hribench data speech --config configs/datasets/speech-small.yaml). About a minute on 2 cores.
defaults: [chapter6-asr]
description: "pocketsphinx on synthetic voices (small profile)"
dataset:
  speech_manifest: data/speech-small/manifest.tsv
  max_utterances: 5
params:
  timing_repeats: 1
sweep:
  # ps_jsgf decodes at ~4x real time here (45 s for 5 utterances): left to the full profile; the
  # grammar decoder is tested in core/speech/jsgf_test.
  params.asr: [ps_generic, ps_domain]
  dataset.voice: ["flite:slt"]
  dataset.condition: [clean, snr10]
outputs:
  title: "Chapter 6: pocketsphinx on synthetic voices (small profile)"
