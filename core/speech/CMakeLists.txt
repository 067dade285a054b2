# core/speech: Chapter 6 - HuRIC corpus reader, command frames (CFR), WER/SER alignment, AcC/AgC
# scoring, the URSUS-style rule parser and its verb-lexicon floor.
hribench_module(speech DEPS hribench_core_util)
