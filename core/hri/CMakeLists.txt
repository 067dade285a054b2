# Use cases that join the perception modules (thesis 7.1 and 7.3: welcoming visitors): people
# tracking on simulated VLP-16 scans, the lifelong object lists of Chapter 4 and the Spanish
# command parser, with the stand-ins the thesis's face recogniser and ASR need here.
hribench_module(hri DEPS hribench_core_people hribench_core_semantic hribench_core_speech
                hribench_core_synth hribench_core_cloud hribench_core_util Eigen3::Eigen)
