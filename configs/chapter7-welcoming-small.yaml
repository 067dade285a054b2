# Chapter 7.3, CI profile: the same single ~1 s job as configs/chapter7-welcoming.yaml.
defaults: [chapter7-welcoming]
description: "Welcoming visitors (thesis 7.3), scripted (small profile = full)"
