// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_DEFORM_INPUT_H
#define ARAP_DEFORM_INPUT_H

// Reading and checking what arap_deform deforms: the mesh (input.cpp), its selection and transform.

#include "options.h"
#include "tool.h"

#include <ARAP/IO/Botsch08.h>
#include <ARAP/IO/Point_handle_file.h>
#include <ARAP/IO/Vertex_target_file.h>

#include <Eigen/Core>

#include <cstddef>
#include <string>
#include <vector>

namespace arap_tool {

// What a run reads besides the mesh, whatever the mesh: the rest positions, the selection, the
// transform and the rigidity weights.
struct Selection_input
{
  std::vector<Point> rest;
  std::vector<ARAP::IO::Selection_status> status;
  Eigen::Matrix4d transform;
  std::vector<Point> targets;   // --targets: by vertex, a handle's target (others unread); empty without it
  std::vector<double> rigidity; // --rigidity, one per rotation cell; empty without it
  std::size_t roi = 0;
  std::size_t control = 0;
  double read_seconds = 0;

  // The target of handle vertex i: its line of --targets, or where the transform takes its rest
  // position.
  Point target(std::size_t i) const
  {
    if(!targets.empty())
      return targets[i];
    const Eigen::Matrix3d linear = transform.topLeftCorner<3, 3>();
    const Eigen::Vector3d shift = transform.topRightCorner<3, 1>();
    const Point& p = rest[i];
    const Eigen::Vector3d t = linear * Eigen::Vector3d(p.x(), p.y(), p.z()) + shift;
    return Point(t.x(), t.y(), t.z());
  }
};

// How the faces of a file that CGAL's halfedge mesh cannot hold as they are (a vertex where separate
// sheets of faces meet, an edge of more than two faces or between faces of opposite orientations)
// were made a mesh: CGAL's orient_polygon_soup() turns faces and splits such points into copies,
// appended after the file's vertices. Empty when the file's faces were a mesh as they are.
struct Mesh_repair
{
  std::size_t file_vertices = 0;
  std::vector<std::size_t> original;           // by mesh vertex: the file's vertex it copies (itself for the file's)
  std::vector<std::vector<std::size_t>> faces; // the file's faces, written back as they were
  std::size_t reoriented_faces = 0;

  bool repaired() const { return !faces.empty(); }
  std::size_t copies() const { return original.size() - file_vertices; }
};

struct Surface_input : Selection_input
{
  Mesh mesh;
  Mesh_repair repair; // rest, status and rigidity then have an entry per mesh vertex, copies included
  std::vector<ARAP::IO::Point_handle> point_handles; // --point-handles
};

// Reads --sel and --def (or --targets, every handle listed once) for `in.rest.size()` vertices, and --rigidity for `cells` rotation cells
// (`cells_what` names them in messages); counts the ROI and the handles. \throws Tool_error (exit_input).
void read_selection_files(const Options& o, Selection_input& in, std::size_t cells, const std::string& cells_what);

// The note on a selection without handles and the line saying what is deformed.
void say_what_is_read(const Options& o, const Selection_input& in, const std::string& mesh_summary);

// The mesh at `path` (its vertices, in the file's order, then the copies of a repair, also in
// `points`); its faces may be polygons unless `triangles_only` says why they may not. Faces that are
// no mesh as they are are repaired (`repair`). \throws Tool_error (exit_input).
Mesh read_mesh(const std::string& path, std::vector<Point>& points, Mesh_repair& repair,
               const std::string& triangles_only = std::string());

// Checks the output locations, reads the mesh, the selection and the transform, and says what it read.
// \throws Tool_error.
Surface_input read_checked_input(const Options& o);

} // namespace arap_tool

#endif // ARAP_DEFORM_INPUT_H
