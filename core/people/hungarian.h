// Minimum-cost rectangular assignment (Hungarian method, Kuhn 1955 / Munkres 1957, in the
// shortest-augmenting-path form of Jonker & Volgenant 1987). Used by the CLEAR-MOT matcher, the
// IDF1 identity matching and the Kalman baseline tracker.
#pragma once

#include <vector>

namespace hribench::people {

// cost[r][c] for r < rows, c < cols (rectangular, all rows the same length). Entries that are not
// finite (NaN or +inf) are forbidden pairs. Returns assignment[r] = column of row r or -1.
// The assignment maximises the number of allowed pairs first and, among those, minimises the total
// cost; ties are broken deterministically (by row/column order).
std::vector<int> SolveAssignment(const std::vector<std::vector<double>>& cost);

}  // namespace hribench::people
