// A JSGF grammar of robot commands learned from annotated transcriptions: the third offline
// recogniser configuration beside pocketsphinx's generic and domain trigram LMs (thesis 6.2.1 used
// three cloud recognisers; none can run here).
//
// Each training command becomes a template: the tokens of every frame element (HuRIC's FrameNet
// spans, of any frame) are replaced by a rule named after the element type (<Theme>, <Goal>, ...),
// the other words stay literal. A rule's alternatives are every span seen for that type. The
// grammar therefore accepts a seen sentence shape with any seen filler of each slot ("bring
// <Theme> to <Goal>" with every Theme and Goal of the training set), which a list of the training
// sentences would not. Overlapping spans (nested frames) keep the longer, earlier one. Templates
// and fillers with a word the recogniser's dictionary lacks are dropped and counted.
#pragma once

#include <set>
#include <string>
#include <vector>

#include "core/speech/huric.h"

namespace hribench::speech {

struct JsgfStats {
  int commands = 0;           // training commands read
  int templates = 0;          // distinct templates written
  int dropped_templates = 0;  // templates with an out-of-dictionary literal or an empty slot
  int rules = 0;              // slot rules written
  int fillers = 0;            // distinct (rule, filler) pairs written
  int dropped_fillers = 0;    // fillers with an out-of-dictionary word
};

// The grammar text ("#JSGF V1.0;", grammar `name`, public rule <command>). Deterministic: rules
// and alternatives in sorted order. An empty `dictionary` accepts every word. Throws
// hribench::Error when no template survives.
std::string TrainJsgf(const std::vector<HuricCommand>& train,
                      const std::set<std::string>& dictionary, JsgfStats* stats = nullptr,
                      const std::string& name = "commands");

}  // namespace hribench::speech
