# Chapter 6 speech, CI profile: 10 commands per corpus, two synthetic voices, clean and 10 dB SNR.
root: third_party/huric/en
out: data/speech-small
max_utterances: 10
voices: ["espeak-ng:en-us", "flite:slt"]
snr_db: [10]
seed: 6
