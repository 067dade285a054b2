#include "core/semantic/classes.h"

#include "core/util/error.h"

namespace hribench::semantic {
namespace {
const char* const kNames[kNumClasses] = {"coffee_mug", "water_bottle", "espresso_maker", "laptop",
                                         "table",      "couch",        "chair",          "other"};
const char* const kDisplay[kNumClasses] = {"coffee mug",      "water bottle", "espresso maker",
                                           "laptop/computer", "table",        "couch",
                                           "chair",           "other"};
}  // namespace

const char* ClassName(SemanticClass c) { return kNames[static_cast<int>(c)]; }
const char* ClassName(int c) {
  HRIBENCH_CHECK(c >= 0 && c < kNumClasses);
  return kNames[c];
}
const char* ClassDisplayName(SemanticClass c) { return kDisplay[static_cast<int>(c)]; }

std::vector<std::string> ClassNames() { return {kNames, kNames + kNumClasses}; }

SemanticClass ClassFromName(const std::string& name) {
  for (int i = 0; i < kNumClasses; ++i)
    if (name == kNames[i]) return static_cast<SemanticClass>(i);
  std::string valid;
  for (int i = 0; i < kNumClasses; ++i) valid += (i ? ", " : "") + std::string(kNames[i]);
  throw Error(StrCat("unknown semantic class '", name, "' (valid: ", valid, ")"));
}

const std::vector<LexicalLabel>& Table41Labels() {
  static const std::vector<LexicalLabel> kLabels = {
      {"n03063599", "coffee mug", SemanticClass::kCoffeeMug},
      {"n03733805", "measuring cup", SemanticClass::kCoffeeMug},
      {"n07930864", "cup", SemanticClass::kCoffeeMug},
      {"n07920052", "espresso", SemanticClass::kCoffeeMug},
      {"n03063689", "coffeepot", SemanticClass::kCoffeeMug},
      {"n04398044", "teapot", SemanticClass::kCoffeeMug},
      {"n04557648", "water bottle", SemanticClass::kWaterBottle},
      {"n03297495", "espresso maker", SemanticClass::kEspressoMaker},
      {"n03180011", "desktop computer", SemanticClass::kLaptop},
      {"n03642806", "laptop, laptop computer", SemanticClass::kLaptop},
      {"n03832673", "notebook, notebook computer", SemanticClass::kLaptop},
      {"n03201208", "dining table, board", SemanticClass::kTable},
      {"n04344873", "studio couch, day bed", SemanticClass::kCouch},
      {"n02791124", "barber chair", SemanticClass::kChair},
      {"n03376595", "folding chair", SemanticClass::kChair},
      {"n04099969", "rocking chair, rocker", SemanticClass::kChair},
  };
  return kLabels;
}

std::vector<float> GroupLexicalProbabilities(const std::vector<std::string>& wnids,
                                             const std::vector<float>& probs) {
  HRIBENCH_CHECK(wnids.size() == probs.size());
  std::vector<float> out(kNumClasses, 0.f);
  for (size_t i = 0; i < wnids.size(); ++i) {
    SemanticClass c = SemanticClass::kOther;
    for (const LexicalLabel& l : Table41Labels())
      if (wnids[i] == l.wnid) c = l.cls;
    out[static_cast<int>(c)] += probs[i];
  }
  return out;
}

std::vector<SemanticClass> LifelongClasses() {
  return {SemanticClass::kLaptop, SemanticClass::kCoffeeMug, SemanticClass::kWaterBottle};
}

}  // namespace hribench::semantic
