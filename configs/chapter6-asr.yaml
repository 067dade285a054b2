# Chapter 6 (thesis 6.3.1 and Table 6.3's ASR rows) with offline stand-ins: pocketsphinx with its
# generic en-us LM, a domain trigram LM and a JSGF grammar of the domain (both learned
# leave-one-subset-out) on synthetic voices
# (hribench data speech --config configs/datasets/speech.yaml), clean and noisy; the transcriptions
# are then parsed by our URSUS-style parser. Tables 6.2 and 6.3 beside the thesis's Google, IBM,
# Bing. Heavy: 108 jobs, each decoding a whole corpus (estimated ~1 h on 2 cores, not measured).
experiment: chapter6
description: "Speech understanding through pocketsphinx on synthetic voices (Tables 6.2, 6.3)"
dataset:
  root: third_party/huric/en
  speech_manifest: data/speech/manifest.tsv
params:
  nlu: ursus
  timing_repeats: 5
sweep:
  dataset.corpus: [RC, GG, S4R]
  params.asr: [ps_generic, ps_domain, ps_jsgf]
  dataset.voice: ["flite:slt", "flite:rms", "espeak-ng:en-us", "espeak-ng:en-gb+f3"]
  dataset.condition: [clean, snr20, snr10]
outputs:
  title: "Chapter 6: pocketsphinx on synthetic voices (stand-ins for the thesis's cloud ASRs)"
