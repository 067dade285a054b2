// Chapter 6's figures (thesis 6.3.1-6.3.2; the thesis prints tables only): WER vs SNR of each
// recogniser, one panel per synthetic voice, and AgC vs WER with one point per recogniser x voice x
// condition x corpus; and the claim the second one tests (a worse WER can still give a better
// understanding, IBM vs Bing in Table 6.3) as a rank correlation on the run's data.
#pragma once

#include "experiments/chapter6/results.h"

namespace hribench::exp::ch6 {

// Both figures and the claim; nothing without ASR jobs (a gold-only run).
void AddAsrFigures(const Ch6Jobs& g, AggregateOutput* out);

// Spearman's rank correlation of x and y (ties share their mean rank); 0 when either is constant
// or fewer than 2 values.
double Spearman(const std::vector<double>& x, const std::vector<double>& y);

}  // namespace hribench::exp::ch6
