// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

// How much each energy changes the enclosed volume of a closed surface: the Botsch & Sorkine 2008
// cactus and cylinder, deformed by their handle transform with the three surface energies
// (Surface_deformation_3) and the four volume energies (deform_surface_through_volume), all with
// the same stopping rule; tet spokes and tet spokes-and-rims also with their negative weights
// clamped (ARAP::Negative_weights::clamp). Prints a markdown table, as in doc/volume.md.
//
//   volume_change [data_dir] [max_iterations=2000] [tolerance=1e-4]

#include <ARAP/IO/Botsch08.h>
#include <ARAP/Surface_deformation_3.h>
#include <ARAP/deform_surface_through_volume.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Surface_mesh.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point;
typedef CGAL::Surface_mesh<Point> Surface;
typedef Surface::Vertex_index Vertex;

struct Problem
{
  Surface surface;
  std::vector<Vertex> roi, controls;
  std::vector<Point> targets;
};

static Problem read_problem(const std::string& dir, const std::string& name)
{
  Problem p;
  std::ifstream in(dir + "/botsch08/" + name + ".off");
  if(!(in >> p.surface))
    throw std::runtime_error("cannot read " + dir + "/botsch08/" + name + ".off");
  const auto status = ARAP::IO::read_selection(dir + "/botsch08/" + name + ".sel", num_vertices(p.surface));
  const Eigen::Matrix4d M = ARAP::IO::read_transform(dir + "/botsch08/" + name + ".def");
  for(Vertex v : vertices(p.surface))
  {
    const auto s = status[std::size_t(v)];
    if(s != ARAP::IO::Selection_status::fixed)
      p.roi.push_back(v);
    if(s == ARAP::IO::Selection_status::control)
    {
      p.controls.push_back(v);
      const Point& q = p.surface.point(v);
      const Eigen::Vector4d t = M * Eigen::Vector4d(q.x(), q.y(), q.z(), 1);
      p.targets.emplace_back(t.x(), t.y(), t.z());
    }
  }
  return p;
}

struct Row
{
  double volume = 0;
  unsigned iterations = 0;
  bool converged = false;
  double seconds = 0;
  std::string mesh;
};

template <class EnergyTag>
static Row surface_row(Problem p, unsigned iterations, double tolerance)
{
  const auto start = std::chrono::steady_clock::now();
  ARAP::Surface_deformation_3<Surface, EnergyTag> deformation(p.surface);
  deformation.insert_roi_vertices(p.roi.begin(), p.roi.end());
  deformation.insert_control_vertices(p.controls.begin(), p.controls.end());
  if(!deformation.preprocess())
    throw ARAP::Deformation_error(deformation.last_report());
  for(std::size_t k = 0; k < p.controls.size(); ++k)
    deformation.set_target_position(p.controls[k], p.targets[k]);
  if(!deformation.deform(iterations, tolerance))
    throw ARAP::Deformation_error(deformation.last_report());
  Row row;
  row.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  row.volume = CGAL::Polygon_mesh_processing::volume(p.surface);
  row.iterations = deformation.last_run().iterations;
  row.converged = deformation.last_run().converged;
  row.mesh = std::to_string(num_vertices(p.surface)) + " v";
  return row;
}

template <class EnergyTag>
static Row volume_row(Problem p, unsigned iterations, double tolerance,
                      ARAP::Negative_weights negative_weights = ARAP::Negative_weights::keep)
{
  const ARAP::Through_volume_report r = ARAP::deform_surface_through_volume<EnergyTag>(
    p.surface, p.roi, p.controls, p.targets,
    ARAP::parameters::negative_weights(
      negative_weights, ARAP::parameters::tolerance(tolerance, CGAL::parameters::number_of_iterations(iterations))));
  Row row;
  row.seconds = r.meshing.seconds + r.deform_seconds;
  row.volume = CGAL::Polygon_mesh_processing::volume(p.surface);
  row.iterations = r.run.iterations;
  row.converged = r.run.converged;
  row.mesh = std::to_string(r.meshing.vertices) + " v, " + std::to_string(r.meshing.cells) + " tets";
  return row;
}

int main(int argc, char** argv)
{
  const std::string dir = argc > 1 ? argv[1] : ARAP_DATA_DIR;
  const unsigned iterations = argc > 2 ? unsigned(std::stoul(argv[2])) : 2000u;
  const double tolerance = argc > 3 ? std::stod(argv[3]) : 1e-4;
  std::printf("| model | energy | mesh solved | volume before | volume after | change | iterations | seconds |\n");
  std::printf("|---|---|---|---|---|---|---|---|\n");
  for(const std::string name : {"cactus", "cylinder"})
  {
    const Problem problem = read_problem(dir, name);
    const double before = CGAL::Polygon_mesh_processing::volume(problem.surface);
    auto print = [&](const char* energy, const Row& r) {
      std::printf("| %s | %s | %s | %.6g | %.6g | %+.2f%% | %u%s | %.1f |\n", name.c_str(), energy, r.mesh.c_str(), before,
                  r.volume, 100 * (r.volume - before) / before, r.iterations, r.converged ? "" : " (not converged)",
                  r.seconds);
      std::fflush(stdout);
    };
    print(ARAP::Spokes_tag::name(), surface_row<ARAP::Spokes_tag>(problem, iterations, tolerance));
    print(ARAP::Spokes_and_rims_tag::name(), surface_row<ARAP::Spokes_and_rims_tag>(problem, iterations, tolerance));
    print(ARAP::SR_ARAP_tag::name(), surface_row<ARAP::SR_ARAP_tag>(problem, iterations, tolerance));
    print(ARAP::Tet_spokes_tag::name(), volume_row<ARAP::Tet_spokes_tag>(problem, iterations, tolerance));
    print("tet-spokes, clamped weights",
          volume_row<ARAP::Tet_spokes_tag>(problem, iterations, tolerance, ARAP::Negative_weights::clamp));
    print(ARAP::Tet_spokes_and_rims_tag::name(), volume_row<ARAP::Tet_spokes_and_rims_tag>(problem, iterations, tolerance));
    print("tet-spokes-and-rims, clamped weights",
          volume_row<ARAP::Tet_spokes_and_rims_tag>(problem, iterations, tolerance, ARAP::Negative_weights::clamp));
    print(ARAP::Tet_elements_tag::name(), volume_row<ARAP::Tet_elements_tag>(problem, iterations, tolerance));
    print(ARAP::Tet_SR_ARAP_tag::name(), volume_row<ARAP::Tet_SR_ARAP_tag>(problem, iterations, tolerance));
  }
  return 0;
}
