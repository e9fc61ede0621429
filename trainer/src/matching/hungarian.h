// Kuhn–Munkres (Hungarian) assignment on a rectangular cost matrix, O(r^2 c) for r <= c:
// the shortest-augmenting-path form with row and column potentials. Each row is added in
// turn and the potentials keep every reduced cost non-negative, so one Dijkstra-like sweep
// per row finds the cheapest way to fit it in.
#pragma once

#include <vector>

namespace puppet::trainer {

// cost[r][c], every row the same length. Returns, for every row, the column assigned to it
// (-1 when there are more rows than columns and the row is left out), minimising the total
// cost over all assignments that use min(rows, cols) pairs. Costs must be finite.
std::vector<int> hungarian_min_cost(const std::vector<std::vector<double>>& cost);

// The same, maximising the total of `score`.
std::vector<int> hungarian_max_score(const std::vector<std::vector<double>>& score);

}  // namespace puppet::trainer
