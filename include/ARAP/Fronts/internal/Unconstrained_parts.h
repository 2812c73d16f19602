// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_UNCONSTRAINED_PARTS_H
#define ARAP_UNCONSTRAINED_PARTS_H

/// \file Fronts/internal/Unconstrained_parts.h
/// \brief The search for the parts of the region of interest that no fixed or control vertex holds
/// (`Unconstrained_parts`).

#include <ARAP/Solver/Energy_terms.h>
#include <ARAP/Solver/Solver_options.h>

#include <cstddef>
#include <utility>
#include <vector>

namespace ARAP {

namespace internal {

// The connected parts of free points that reach no held point, through the neighbours of each
// point. `is_free[i]` says whether point i is free; `is_held[i]` whether a soft constraint holds it;
// `neighbours(i, f)` calls `f(j)` for every neighbour j of point i (j may be any index; those
// outside `is_free` are ignored). Fills `parts` (one entry per unheld part, its points) and returns
// their number.
template <class Neighbours>
std::size_t unconstrained_parts_of(const std::vector<char>& is_free, const std::vector<char>& is_held,
                                   const Neighbours& neighbours, std::vector<std::vector<std::size_t>>& parts)
{
  parts.clear();
  const std::size_t n = is_free.size();
  std::vector<char> seen(n, 0);
  std::vector<std::size_t> stack, component;
  for(std::size_t s = 0; s < n; ++s)
  {
    if(!is_free[s] || seen[s])
      continue;
    bool anchored = false;
    component.clear();
    stack.assign(1, s);
    seen[s] = 1;
    while(!stack.empty())
    {
      const std::size_t i = stack.back();
      stack.pop_back();
      component.push_back(i);
      anchored = anchored || is_held[i];
      neighbours(i, [&](std::size_t j) {
        if(j >= n)
          return;
        if(!is_free[j])
          anchored = true;
        else if(!seen[j])
        {
          seen[j] = 1;
          stack.push_back(j);
        }
      });
    }
    if(!anchored)
      parts.push_back(component);
  }
  return parts.size();
}

// Unconstrained_parts::keep: the parts of free points that reach no fixed point, control vertex or
// soft constraint become fixed where they are (`is_free[i]` becomes 0 on them). Returns the number
// of parts and of their points.
template <class Neighbours>
std::pair<std::size_t, std::size_t> hold_unconstrained_parts(const std::vector<Soft_constraint>& soft_constraints,
                                                             const Neighbours& neighbours,
                                                             std::vector<char>& is_free)
{
  std::vector<char> is_held(is_free.size(), 0);
  for(const Soft_constraint& s : soft_constraints)
    for(int k = 0; k < Soft_constraint::max_points; ++k)
      if(s.b[k] != 0 && s.point[k] < is_held.size())
        is_held[s.point[k]] = 1;
  std::vector<std::vector<std::size_t>> parts;
  unconstrained_parts_of(is_free, is_held, neighbours, parts);
  std::size_t points = 0;
  for(const std::vector<std::size_t>& part : parts)
  {
    points += part.size();
    for(std::size_t i : part)
      is_free[i] = 0;
  }
  return {parts.size(), points};
}

} // namespace internal

} // namespace ARAP

#endif // ARAP_UNCONSTRAINED_PARTS_H
