# Chapter 7.3: the welcoming-visitors use case, scripted (core/hri/welcoming.h): a known and an
# unknown visitor enter a SYNTHETIC flat, the tracker notices them, an ORACLE stands in for face
# recognition, and the Spanish requests of Table 7.2 go through our parser. One job, ~1 s.
experiment: chapter7_welcoming
description: "Welcoming visitors (thesis 7.3), scripted on simulated VLP-16 scans"
dataset:
  person_mesh: data/meshes/man.off
outputs:
  title: "Chapter 7.3: welcoming visitors (scripted; face recognition is an oracle)"
