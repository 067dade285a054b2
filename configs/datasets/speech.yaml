# Chapter 6 speech: every used command of RC, GG and S4R (210) in four synthetic voices (stand-ins
# for the thesis's speakers), clean and at 20 and 10 dB SNR.
root: third_party/huric/en
out: data/speech
max_utterances: 0
voices: ["espeak-ng:en-us", "espeak-ng:en-gb+f3", "flite:slt", "flite:rms"]
snr_db: [20, 10]
seed: 6
