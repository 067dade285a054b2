// Command Frame Representation (thesis 6.1, RoCKIn@Home FBM3):
//   BRINGING(theme:"the garbage", goal:"to the kitchen") # TAKING(theme:"the box")
// A command is a sequence of frames ('#' separates them, executed in order); each frame is an
// action with role:"text" arguments.
#pragma once

#include <string>
#include <vector>

namespace hribench::speech {

struct CfrArgument {
  std::string role;  // goal, path, theme, ground, source, beneficiary
  std::string text;  // the argument's words, lower-case, single spaces ("to the kitchen")
  std::string head;  // its semantic head word ("kitchen"): the head-only variant of AgC
};

struct CommandFrame {
  std::string action;  // MOTION, SEARCHING, TAKING, PLACING, BRINGING
  std::vector<CfrArgument> args;
};

using Cfr = std::vector<CommandFrame>;

// The FBM3 text form: frames joined by " # ", arguments as role:"text" separated by ", ".
// An empty Cfr (not interpretable) is "".
std::string FormatCfr(const Cfr& cfr);

// Parses the text form (heads = last word of each argument unless written role:"text"@head).
// Throws hribench::Error naming `source` and the character position on malformed text.
Cfr ParseCfr(const std::string& text, const std::string& source);

}  // namespace hribench::speech
