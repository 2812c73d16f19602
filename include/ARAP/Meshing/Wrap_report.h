// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_WRAP_REPORT_H
#define ARAP_WRAP_REPORT_H

/// \file Meshing/Wrap_report.h
/// \brief What `wrap_and_tetrahedralize()` reports, without the alpha wrap or TetGen: for code that
/// passes a report on (a process that meshes for another, a report printer) without meshing.

#include <ARAP/Meshing/Tetrahedralization_error.h>

#include <array>
#include <cstddef>
#include <vector>

namespace ARAP {

/// \brief An input vertex TetGen did not insert, as a combination of the tetrahedron that contains it.
struct Wrap_embedding
{
  std::size_t input_vertex = 0;          ///< the vertex index in the input surface
  std::array<std::size_t, 4> tet{};      ///< the containing tetrahedron's vertices
  std::array<double, 4> weights{};       ///< its barycentric coordinates there (sum 1)
};

/// \brief What `wrap_and_tetrahedralize()` did: the wrap and the tetrahedral mesh of its inside.
struct Wrap_report
{
  double alpha = 0;                ///< the alpha used
  double offset = 0;               ///< the offset used
  std::size_t wrap_vertices = 0;   ///< vertices of the wrap: tetrahedral vertices 0 .. wrap_vertices-1
  std::size_t wrap_faces = 0;      ///< triangles of the wrap
  double wrap_seconds = 0;         ///< wall time of the alpha wrap
  Tetrahedralization_report meshing; ///< TetGen's run on the wrap, with the input's vertices inserted
  /// the input vertices TetGen did not keep (closer to another vertex than it resolves), embedded
  /// instead; their `vertex_of` is `std::size_t(-1)`
  std::vector<Wrap_embedding> embedded;
  /// tetrahedra of TetGen's output too flat for the energies (coplanar corners, or a volume
  /// `tet_cotangent_weights()` calls degenerate), left out of the mesh
  std::size_t flat_cells = 0;
  /// the input vertices in no face and outside the wrap (which encloses faces only): neither
  /// tetrahedral vertices nor embedded (`vertex_of` `std::size_t(-1)`)
  std::vector<std::size_t> isolated;
};

} // namespace ARAP

#endif // ARAP_WRAP_REPORT_H
