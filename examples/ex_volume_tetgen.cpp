// Volume ARAP through TetGen: a closed surface deformed as the boundary of a solid, compared with
// the surface energy on the same Botsch08 problem. Needs ARAP::TetGen_support (TetGen is AGPL).
//
//   ex_volume_tetgen [MESH.off [OUT.off]]   (default: the Botsch08 cylinder, its .sel and .def)
//
// OUT.off, when given, receives the surface deformed through the volume (doc/render_figures.sh
// uses it). Returns 0 if: the handles are at their targets with both energies, and the enclosed
// volume changes less through the volume (tet elements) than with spokes and rims on the surface.

#include <ARAP/IO/Botsch08.h>
#include <ARAP/deform_surface.h>
#include <ARAP/deform_surface_through_volume.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <cmath>
#include <iostream>
#include <string>
#include <vector>

#ifndef ARAP_DATA_DIR
#define ARAP_DATA_DIR "data"
#endif

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef Kernel::Point_3 Point;
typedef CGAL::Surface_mesh<Point> Mesh;
typedef Mesh::Vertex_index vertex_descriptor;

int main(int argc, char** argv)
{
  const std::string mesh_path = argc > 1 ? argv[1] : ARAP_DATA_DIR "/botsch08/cylinder.off";
  const std::string stem = mesh_path.substr(0, mesh_path.rfind('.'));
  Mesh rest;
  if(!CGAL::IO::read_polygon_mesh(mesh_path, rest))
  {
    std::cerr << "cannot read " << mesh_path << '\n';
    return 1;
  }
  const auto selection = ARAP::IO::read_selection(stem + ".sel", num_vertices(rest));
  const Eigen::Matrix4d transform = ARAP::IO::read_transform(stem + ".def");
  std::vector<vertex_descriptor> roi, handles;
  std::vector<Point> targets;
  for(vertex_descriptor v : vertices(rest))
  {
    if(selection[v] != ARAP::IO::Selection_status::fixed)
      roi.push_back(v);
    if(selection[v] == ARAP::IO::Selection_status::control)
    {
      const Point& p = rest.point(v);
      const Eigen::Vector4d t = transform * Eigen::Vector4d(p.x(), p.y(), p.z(), 1);
      handles.push_back(v);
      targets.emplace_back(t.x(), t.y(), t.z());
    }
  }

  //! [through volume]
  Mesh solid = rest;
  ARAP::Through_volume_report report;
  try
  {
    // TetGen fills the inside (surface vertices kept, radius-edge ratio 2), Volume_deformation_3
    // deforms the tetrahedra, and the surface takes the positions of its tetrahedral vertices.
    report = ARAP::deform_surface_through_volume<ARAP::Tet_elements_tag>(
      solid, roi, handles, targets,
      ARAP::parameters::tolerance(1e-4, CGAL::parameters::number_of_iterations(500)));
  }
  catch(const std::exception& e) // Tetrahedralization_error, Deformation_error: `solid` is unchanged
  {
    std::cerr << "volume deformation failed: " << e.what() << '\n';
    return 1;
  }
  std::cout << report.meshing.vertices << " tetrahedral vertices, " << report.meshing.cells << " tetrahedra (TetGen -"
            << report.meshing.switches << ", " << report.meshing.seconds << " s), " << report.run.iterations
            << " iterations\n";
  //! [through volume]

  Mesh shell = rest;
  ARAP::deform_surface<ARAP::Spokes_and_rims_tag>(
    shell, roi, handles, targets, ARAP::parameters::tolerance(1e-4, CGAL::parameters::number_of_iterations(500)));

  namespace PMP = CGAL::Polygon_mesh_processing;
  const double v0 = PMP::volume(rest), v_shell = PMP::volume(shell), v_solid = PMP::volume(solid);
  std::cout << "enclosed volume: rest " << v0 << ", spokes and rims " << v_shell << " (" << 100 * (v_shell / v0 - 1)
            << "%), tet elements " << v_solid << " (" << 100 * (v_solid / v0 - 1) << "%)\n";

  if(argc > 2 && !CGAL::IO::write_polygon_mesh(argv[2], solid, CGAL::parameters::stream_precision(17)))
  {
    std::cerr << "cannot write " << argv[2] << '\n';
    return 1;
  }

  int failures = 0;
  auto check = [&](bool ok, const char* what) {
    std::cout << (ok ? "ok:     " : "FAILED: ") << what << '\n';
    failures += ok ? 0 : 1;
  };
  double handle_error = 0;
  for(std::size_t k = 0; k < handles.size(); ++k)
    handle_error = (std::max)({handle_error, std::sqrt(CGAL::squared_distance(solid.point(handles[k]), targets[k])),
                               std::sqrt(CGAL::squared_distance(shell.point(handles[k]), targets[k]))});
  check(handle_error < 1e-9, "the handles are at their targets");
  check(std::abs(v_solid - v0) < std::abs(v_shell - v0), "the volume energy keeps the volume better");
  return failures == 0 ? 0 : 1;
}
