// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_INTERNAL_INTRINSIC_DELAUNAY_H
#define ARAP_INTERNAL_INTRINSIC_DELAUNAY_H

// The intrinsic Delaunay triangulation of a triangle mesh (Bobenko and Springborn 2007; Sharp, Soliman
// and Crane 2019): edges are flipped on their lengths alone, the surface's metric unchanged, until the
// two angles opposite every interior edge sum to at most pi. Its cotangent weights (half the sum of
// the cotangents opposite an edge) are then non-negative, and where the mesh is already Delaunay
// nothing is flipped and they are the mesh's cotangent weights. A flip replaces the diagonal of the
// two triangles on an edge by the other one, whose length the planar layout of the two triangles
// gives; the new edge joins two vertices that may share no mesh edge.
//
// The triangulation is kept a simplicial complex: an edge whose flip would join a vertex to itself or
// two vertices already joined is left as it is (a rare case, counted in `kept`), so that every vertex
// pair is at most one edge and every vertex's triangles form its umbrella. No CGAL here.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <unordered_set>
#include <utility>
#include <vector>

namespace ARAP {
namespace internal {

struct Intrinsic_triangulation
{
  // Triangle t has the vertices triangles[t], in the orientation of the mesh; lengths[t][k] is the
  // length of its edge from triangles[t][k] to triangles[t][(k + 1) % 3].
  std::vector<std::array<std::uint32_t, 3>> triangles;
  std::vector<std::array<double, 3>> lengths;
  std::size_t flips = 0; // edges flipped
  std::size_t kept = 0;  // flips refused (see above)
  std::size_t non_delaunay_edges = 0; // interior edges of the input that were not Delaunay
};

// Twice the area of a triangle of side lengths a, b, c (Kahan's stable Heron formula), 0 for lengths
// that violate the triangle inequality.
inline double twice_area_from_lengths(double a, double b, double c)
{
  // sort a >= b >= c
  if(a < b)
    std::swap(a, b);
  if(a < c)
    std::swap(a, c);
  if(b < c)
    std::swap(b, c);
  const double s = (a + (b + c)) * (c - (a - b)) * (c + (a - b)) * (a + (b - c));
  return s > 0 ? 0.5 * std::sqrt(s) : 0.0;
}

// Whether a triangle of these side lengths has zero area: twice its area at most 1e-12 times the
// square of its longest edge, the test the mesh's triangles get (is_flat_triangle).
inline bool is_flat_from_lengths(double a, double b, double c)
{
  const double longest = (std::max)({a, b, c});
  return !(twice_area_from_lengths(a, b, c) > 1e-12 * longest * longest);
}

// The cotangent of the angle opposite the side of length a in the triangle of sides a, b, c: 0 for a
// flat triangle, as the mesh's cotangents (cotangent_at, CGAL's Weights).
inline double cotangent_opposite(double a, double b, double c)
{
  const double twice_area = twice_area_from_lengths(a, b, c);
  return twice_area > 0 ? (b * b + c * c - a * a) / (2 * twice_area) : 0.0;
}

// The sum of the cotangents opposite halfedge (t, k) in its two triangles, for the Delaunay test; a
// flat triangle's angle opposite its longest side is pi, whose cotangent is taken as -infinity, so
// that such an edge is flipped.
inline double cotangent_for_test(double a, double b, double c)
{
  const double twice_area = twice_area_from_lengths(a, b, c);
  const double num = b * b + c * c - a * a;
  if(twice_area > 0)
    return num / (2 * twice_area);
  return num < 0 ? -std::numeric_limits<double>::infinity() : 0.0;
}

// The intrinsic Delaunay triangulation of the triangles `tris` (vertex indices below `num_vertices`,
// consistently oriented, each edge in at most two triangles) with the edge lengths of `points` (any
// type with operator[] giving x, y, z). Border edges are never flipped.
template <class Points>
Intrinsic_triangulation intrinsic_delaunay(const std::vector<std::array<std::uint32_t, 3>>& tris, const Points& points)
{
  Intrinsic_triangulation it;
  it.triangles = tris;
  const std::size_t nt = tris.size();
  it.lengths.resize(nt);
  auto dist = [&points](std::uint32_t a, std::uint32_t b) {
    const double dx = double(points[a][0]) - double(points[b][0]), dy = double(points[a][1]) - double(points[b][1]),
                 dz = double(points[a][2]) - double(points[b][2]);
    return std::sqrt(dx * dx + dy * dy + dz * dz);
  };
  auto key = [](std::uint32_t a, std::uint32_t b) {
    return a < b ? (std::uint64_t(a) << 32) | b : (std::uint64_t(b) << 32) | a;
  };
  // Halfedge 3t + k runs from triangles[t][k] to triangles[t][(k + 1) % 3]; twin[h] is the halfedge of
  // the other triangle on its edge, or none on the border.
  const std::size_t none = std::numeric_limits<std::size_t>::max();
  std::vector<std::size_t> twin(3 * nt, none);
  {
    std::vector<std::pair<std::uint64_t, std::size_t>> directed; // (a << 32 | b, halfedge)
    directed.reserve(3 * nt);
    for(std::size_t t = 0; t < nt; ++t)
      for(int k = 0; k < 3; ++k)
      {
        const std::uint32_t a = tris[t][k], b = tris[t][(k + 1) % 3];
        it.lengths[t][k] = dist(a, b);
        directed.emplace_back((std::uint64_t(a) << 32) | b, 3 * t + k);
      }
    std::sort(directed.begin(), directed.end());
    for(const auto& [ab, h] : directed)
    {
      const std::uint64_t ba = (ab << 32) | (ab >> 32);
      auto o = std::lower_bound(directed.begin(), directed.end(), std::make_pair(ba, std::size_t(0)));
      if(o != directed.end() && o->first == ba)
        twin[h] = o->second;
    }
  }
  std::unordered_set<std::uint64_t> edges;
  edges.reserve(3 * nt);
  for(std::size_t t = 0; t < nt; ++t)
    for(int k = 0; k < 3; ++k)
      edges.insert(key(tris[t][k], tris[t][(k + 1) % 3]));

  auto vertex = [&it](std::size_t h) { return it.triangles[h / 3][h % 3]; };
  auto length = [&it](std::size_t h) { return it.lengths[h / 3][h % 3]; };
  auto next = [](std::size_t h) { return 3 * (h / 3) + (h % 3 + 1) % 3; };
  auto prev = [](std::size_t h) { return 3 * (h / 3) + (h % 3 + 2) % 3; };
  // The sum of the cotangents opposite the edge of h in its two triangles.
  auto cot_sum = [&](std::size_t h) {
    const std::size_t g = twin[h];
    return cotangent_for_test(length(h), length(next(h)), length(prev(h))) +
           cotangent_for_test(length(g), length(next(g)), length(prev(g)));
  };
  // The Delaunay test with a margin for round-off: angles summing to pi (cocircular vertices, a flat
  // square's diagonals) are Delaunay either way.
  const double tolerance = 1e-12;
  auto is_delaunay = [&](std::size_t h) { return twin[h] == none || !(cot_sum(h) < -tolerance); };

  std::vector<std::size_t> queue;
  std::vector<char> queued(3 * nt, 0);
  for(std::size_t h = 0; h < 3 * nt; ++h)
    if(twin[h] != none && h < twin[h])
    {
      queue.push_back(h);
      queued[h] = 1;
      if(!is_delaunay(h))
        ++it.non_delaunay_edges;
    }
  // Every flip lowers a bounded energy in exact arithmetic; the cap guards against round-off cycles.
  const std::size_t max_flips = 100 * (3 * nt + 1);
  std::size_t head = 0;
  while(head < queue.size())
  {
    // A queued slot holds whatever edge the flips since left there, possibly a border one.
    const std::size_t h = queue[head++];
    queued[h] = 0;
    const std::size_t g = twin[h];
    if(g == none || is_delaunay(h))
      continue;
    // h = a -> b in triangle (a, b, c); g = b -> a in triangle (b, a, d).
    const std::uint32_t a = vertex(h), b = vertex(g), c = vertex(prev(h)), d = vertex(prev(g));
    if(c == d || edges.count(key(c, d)) || it.flips >= max_flips)
    {
      ++it.kept;
      continue;
    }
    const double lab = length(h), lbc = length(next(h)), lca = length(prev(h));
    const double lad = length(next(g)), ldb = length(prev(g));
    // Planar layout: a at the origin, b on the x axis, c above, d below.
    const double cx = (lab * lab + lca * lca - lbc * lbc) / (2 * lab);
    const double cy = std::sqrt((std::max)(0.0, lca * lca - cx * cx));
    const double dx = (lab * lab + lad * lad - ldb * ldb) / (2 * lab);
    const double dy = -std::sqrt((std::max)(0.0, lad * lad - dx * dx));
    const double lcd = std::sqrt((cx - dx) * (cx - dx) + (cy - dy) * (cy - dy));
    // The outer halfedges and their twins: b -> c, c -> a (triangle of h); a -> d, d -> b (of g).
    const std::size_t hbc = next(h), hca = prev(h), had = next(g), hdb = prev(g);
    const std::size_t tbc = twin[hbc], tca = twin[hca], tad = twin[had], tdb = twin[hdb];
    // New triangles: T1 = (a, d, c) in the slots of h's triangle, T2 = (d, b, c) in g's.
    const std::size_t t1 = h / 3, t2 = g / 3;
    it.triangles[t1] = {a, d, c};
    it.lengths[t1] = {lad, lcd, lca};
    it.triangles[t2] = {d, b, c};
    it.lengths[t2] = {ldb, lbc, lcd};
    auto link = [&twin, none](std::size_t x, std::size_t y) {
      twin[x] = y;
      if(y != none)
        twin[y] = x;
    };
    link(3 * t1 + 0, tad);        // a -> d
    link(3 * t1 + 1, 3 * t2 + 2); // d -> c with c -> d
    link(3 * t1 + 2, tca);        // c -> a
    link(3 * t2 + 0, tdb);        // d -> b
    link(3 * t2 + 1, tbc);        // b -> c
    edges.erase(key(a, b));
    edges.insert(key(c, d));
    ++it.flips;
    // The four outer edges may have stopped being Delaunay.
    for(std::size_t x : {3 * t1 + 0, 3 * t1 + 2, 3 * t2 + 0, 3 * t2 + 1})
      if(twin[x] != none && !queued[x] && !queued[twin[x]])
      {
        queue.push_back(x);
        queued[x] = 1;
      }
  }
  return it;
}

// The triangles around each vertex and its neighbours, in compressed runs: the triangles of vertex v
// are triangles_of[triangle_offsets[v] .. triangle_offsets[v + 1]), its neighbours (the other vertices
// of those triangles, each once, in order of first appearance) neighbours[neighbour_offsets[v] ..).
struct Intrinsic_umbrellas
{
  std::vector<std::size_t> triangle_offsets, triangles_of, neighbour_offsets;
  std::vector<std::uint32_t> neighbours;
};

inline Intrinsic_umbrellas umbrellas_of(const Intrinsic_triangulation& it, std::size_t num_vertices)
{
  Intrinsic_umbrellas u;
  u.triangle_offsets.assign(num_vertices + 1, 0);
  for(const auto& t : it.triangles)
    for(std::uint32_t v : t)
      ++u.triangle_offsets[v + 1];
  for(std::size_t v = 0; v < num_vertices; ++v)
    u.triangle_offsets[v + 1] += u.triangle_offsets[v];
  u.triangles_of.resize(u.triangle_offsets.back());
  std::vector<std::size_t> fill(u.triangle_offsets.begin(), u.triangle_offsets.end() - 1);
  for(std::size_t t = 0; t < it.triangles.size(); ++t)
    for(std::uint32_t v : it.triangles[t])
      u.triangles_of[fill[v]++] = t;
  u.neighbour_offsets.assign(1, 0);
  for(std::size_t v = 0; v < num_vertices; ++v)
  {
    const std::size_t first = u.neighbours.size();
    for(std::size_t k = u.triangle_offsets[v]; k < u.triangle_offsets[v + 1]; ++k)
      for(std::uint32_t w : it.triangles[u.triangles_of[k]])
        if(w != v && std::find(u.neighbours.begin() + std::ptrdiff_t(first), u.neighbours.end(), w) == u.neighbours.end())
          u.neighbours.push_back(w);
    u.neighbour_offsets.push_back(u.neighbours.size());
  }
  return u;
}

} // namespace internal
} // namespace ARAP

#endif // ARAP_INTERNAL_INTRINSIC_DELAUNAY_H
