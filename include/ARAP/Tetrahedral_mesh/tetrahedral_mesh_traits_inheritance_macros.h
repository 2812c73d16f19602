// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

/// \file Tetrahedral_mesh/tetrahedral_mesh_traits_inheritance_macros.h
/// \brief Makes a class derived from a model of @ref TetrahedralMesh a model too, through its base.
///
/// It specializes `ARAP::Tetrahedral_mesh_traits` for the derived class as the base's traits, so that
/// descriptors, ranges and property maps are the base's.
///
/// No include guard on purpose: like `CGAL/boost/graph/graph_traits_inheritance_macros.h`, this header
/// is included once per derived class, after defining
///
/// | macro | meaning |
/// |---|---|
/// | `ARAP_TETRAHEDRAL_MESH_INHERITANCE_CLASS_NAME` | the derived class (may name the template parameters) |
/// | `ARAP_TETRAHEDRAL_MESH_INHERITANCE_BASE_CLASS_NAME` | a model of `TetrahedralMesh` it derives from |
/// | `ARAP_TETRAHEDRAL_MESH_INHERITANCE_TEMPLATE_PARAMS` | (optional) the template parameter list, e.g. `class GT, class TDS`; without it the specialization is `template <>` |
///
/// and it undefines the three macros. Including it without the first two is an `#error`.
///
/// \code
/// #define ARAP_TETRAHEDRAL_MESH_INHERITANCE_TEMPLATE_PARAMS class GT, class TDS
/// #define ARAP_TETRAHEDRAL_MESH_INHERITANCE_CLASS_NAME My_triangulation<GT, TDS>
/// #define ARAP_TETRAHEDRAL_MESH_INHERITANCE_BASE_CLASS_NAME CGAL::Triangulation_3<GT, TDS>
/// #include <ARAP/Tetrahedral_mesh/tetrahedral_mesh_traits_inheritance_macros.h>
/// \endcode
///
/// `Triangulation_3_as_tetrahedral_mesh.h` uses it for CGAL's Delaunay and regular triangulations,
/// `C3T3_as_tetrahedral_mesh.h` for the triangulation of `CGAL::Mesh_triangulation_3<...>::type`.

#include <ARAP/Tetrahedral_mesh/Tetrahedral_mesh_traits.h>

#if !defined(ARAP_TETRAHEDRAL_MESH_INHERITANCE_CLASS_NAME) || !defined(ARAP_TETRAHEDRAL_MESH_INHERITANCE_BASE_CLASS_NAME)
#error "define ARAP_TETRAHEDRAL_MESH_INHERITANCE_CLASS_NAME and ARAP_TETRAHEDRAL_MESH_INHERITANCE_BASE_CLASS_NAME before including ARAP/Tetrahedral_mesh/tetrahedral_mesh_traits_inheritance_macros.h"
#else

namespace ARAP {

#ifdef ARAP_TETRAHEDRAL_MESH_INHERITANCE_TEMPLATE_PARAMS
template <ARAP_TETRAHEDRAL_MESH_INHERITANCE_TEMPLATE_PARAMS>
#else
template <>
#endif
struct Tetrahedral_mesh_traits<ARAP_TETRAHEDRAL_MESH_INHERITANCE_CLASS_NAME>
  : Tetrahedral_mesh_traits<ARAP_TETRAHEDRAL_MESH_INHERITANCE_BASE_CLASS_NAME>
{};

} // namespace ARAP

#undef ARAP_TETRAHEDRAL_MESH_INHERITANCE_CLASS_NAME
#undef ARAP_TETRAHEDRAL_MESH_INHERITANCE_BASE_CLASS_NAME
#ifdef ARAP_TETRAHEDRAL_MESH_INHERITANCE_TEMPLATE_PARAMS
#undef ARAP_TETRAHEDRAL_MESH_INHERITANCE_TEMPLATE_PARAMS
#endif

#endif
