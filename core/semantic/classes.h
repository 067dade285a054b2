// Semantic map classes of the thesis's Chapter 4 (Table 4.1): the CNN's ImageNet labels grouped
// into seven object classes plus "other" (all the remaining labels). Our labellers predict these
// classes directly (no pretrained CNN is reachable, issue 18); the ImageNet grouping is kept as
// data so the report can print Table 4.1 and the grouping rule (probabilities of grouped labels
// accumulate, thesis 4.2.1) can be applied to any N-label distribution.
#pragma once

#include <string>
#include <vector>

namespace hribench::semantic {

enum class SemanticClass {
  kCoffeeMug = 0,
  kWaterBottle,
  kEspressoMaker,
  kLaptop,  // "laptop/computer"
  kTable,
  kCouch,
  kChair,
  kOther,  // everything else (walls, floor, shelves, plants, ...)
};
constexpr int kNumClasses = 8;

// "coffee_mug", "water_bottle", "espresso_maker", "laptop", "table", "couch", "chair", "other".
const char* ClassName(SemanticClass c);
const char* ClassName(int c);
// Throws hribench::Error listing the valid names.
SemanticClass ClassFromName(const std::string& name);
std::vector<std::string> ClassNames();
// Table 4.1's display name ("coffee mug", "laptop/computer", ...).
const char* ClassDisplayName(SemanticClass c);

// One row of Table 4.1: an ImageNet synset grouped into a semantic class.
struct LexicalLabel {
  const char* wnid;   // "n03063599"
  const char* words;  // "coffee mug"
  SemanticClass cls;
};
// The 16 CNN labels of Table 4.1 (every other label maps to kOther).
const std::vector<LexicalLabel>& Table41Labels();

// Grouping of thesis 4.2.1: the probability of a semantic class is the sum of the probabilities of
// its lexical labels; labels not in Table 4.1 accumulate into kOther. `wnids[i]` is the synset of
// `probs[i]`. Returns kNumClasses values.
std::vector<float> GroupLexicalProbabilities(const std::vector<std::string>& wnids,
                                             const std::vector<float>& probs);

// Classes the lifelong localisation tracks (thesis 4.3.4: laptop, coffee mug, water bottle).
std::vector<SemanticClass> LifelongClasses();

}  // namespace hribench::semantic
