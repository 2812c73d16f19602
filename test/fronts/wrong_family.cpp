// Built to fail (CTest's energy_of_the_wrong_family): a surface energy tag, even one declared outside
// the package, is refused by the volume front at compile time with the front's message.
#include <ARAP/Tetrahedral_mesh/Tetrahedral_mesh_3.h>
#include <ARAP/Volume_deformation_3.h>

#include <CGAL/Simple_cartesian.h>

namespace my_energies {
struct Surface_only_tag
{
  static constexpr const char* name() { return "surface-only"; }
  static constexpr ARAP::Energy_family family = ARAP::Energy_family::surface;
  static constexpr ARAP::Rotation_cells cells = ARAP::Rotation_cells::vertices;
  static constexpr bool smooth_rotations = false;
};
} // namespace my_energies

int main()
{
  typedef ARAP::Tetrahedral_mesh_3<CGAL::Simple_cartesian<double>::Point_3> Tet_mesh;
  Tet_mesh mesh;
  ARAP::Volume_deformation_3<Tet_mesh, my_energies::Surface_only_tag> deformation(mesh);
  return deformation.preprocess() ? 0 : 1;
}
