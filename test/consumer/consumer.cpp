// A user's program: finds the installed package, deforms a mesh, checks the handle reached its target.
#include <ARAP/deform_surface.h>

#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>

#include <cmath>
#include <iostream>

int main(int argc, char** argv)
{
  typedef CGAL::Simple_cartesian<double>::Point_3 Point;
  typedef CGAL::Surface_mesh<Point> Mesh;
  Mesh mesh;
  if(argc < 2 || !CGAL::IO::read_polygon_mesh(argv[1], mesh))
    return 1;
  std::vector<Mesh::Vertex_index> roi(mesh.vertices().begin(), mesh.vertices().end());
  std::vector<Mesh::Vertex_index> controls{roi.front(), roi.back()};
  std::vector<Point> targets{mesh.point(roi.front()) + CGAL::Simple_cartesian<double>::Vector_3(0, 0, 0.1),
                             mesh.point(roi.back())};
  ARAP::deform_surface(mesh, roi, controls, targets, CGAL::parameters::number_of_iterations(3));
  const double d = std::sqrt(CGAL::squared_distance(mesh.point(roi.front()), targets.front()));
  std::cout << "handle distance to target: " << d << "\n";
  return d < 1e-12 ? 0 : 1;
}
