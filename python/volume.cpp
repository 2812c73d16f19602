// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

// arap.VolumeDeformation (ARAP::Volume_deformation_3 over an ARAP::Tetrahedral_mesh_3), and with
// TetGen arap.tetrahedralize and arap.deform_through_volume, as arap_deform runs them
// (examples/arap_deform/run_volume.cpp).

#include "bindings.h"
#include "session_binding.h"
#include "surface_mesh.h"

#include <ARAP/Tetrahedral_mesh/Tetrahedral_mesh_3.h>
#include <ARAP/Volume_deformation_3.h>
#include <ARAP/Energies/Volume_energy_tags.h>

#if defined(ARAP_TETGEN_ENABLED)
#include <ARAP/deform_surface_through_volume.h>
#include <ARAP/Meshing/tetrahedralize.h>

#include <ARAP/IO/Point_handle_file.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/property_map.h>
#endif

#include <optional>
#include <vector>

namespace arap_python {

namespace {

typedef ARAP::Tetrahedral_mesh_3<Point> Tet_mesh;

template <class Tag>
class Volume_owner
{
public:
  typedef ARAP::Volume_deformation_3<Tet_mesh, Tag> Front;
  explicit Volume_owner(Tet_mesh&& mesh) : m_mesh(std::move(mesh)) {}

protected:
  static constexpr std::size_t element_corners = 4;

  // The front, as arap_deform's make_front() makes it for a tetrahedral mesh file.
  template <class NamedParameters>
  void make_front(std::optional<Front>& front, const NamedParameters& np, const std::vector<double>& rigidity)
  {
    if(rigidity.empty())
      front.emplace(m_mesh, np);
    else
      front.emplace(m_mesh, ARAP::parameters::cell_weight_map(CGAL::make_property_map(rigidity), np));
  }
  Tet_mesh& mesh() { return m_mesh; }
  std::size_t size() const { return m_mesh.number_of_vertices(); }
  const std::vector<std::size_t>& original() const { return m_no_copies; }
  static std::size_t vertex(std::size_t i) { return i; }
  static Point point(double x, double y, double z) { return Point(x, y, z); }
  const Point& position(std::size_t v) const { return m_mesh.points()[v]; }

  std::size_t num_elements() const { return m_mesh.number_of_cells(); }
  void check_element(std::size_t, const std::string&, std::size_t) const {}
  static std::size_t insert_point(Front& front, std::size_t c, const Checked_array& b, std::size_t row, double weight)
  {
    return front.insert_soft_control_point(c, {b.real(row, 0), b.real(row, 1), b.real(row, 2), b.real(row, 3)}, weight);
  }

private:
  Tet_mesh m_mesh;
  std::vector<std::size_t> m_no_copies;
};

std::unique_ptr<Session> make_session(const Options& o, py::handle TV, py::handle T, py::handle rigidity)
{
  const Checked_array v = Checked_array(TV, "TV").points();
  const Checked_array t = Checked_array(T, "T").index_rows(v.rows(), 4, true);
  // The rigidity weights are per rotation cell: per vertex, or per tetrahedron for element cells.
  bool element_cells = false;
  dispatch_energy(ARAP::Volume_energies(), o.energy,
                  [&](auto tag) { element_cells = decltype(tag)::cells == ARAP::Rotation_cells::tetrahedra; });
  std::vector<double> weights =
    rigidity_argument(rigidity, element_cells ? t.rows() : v.rows(),
                      element_cells ? "rigidity (one weight per tetrahedron: the energy's cells are tetrahedra)"
                                    : "rigidity (one weight per vertex)");
  std::vector<Point> points;
  points.reserve(v.rows());
  for(std::size_t i = 0; i < v.rows(); ++i)
    points.emplace_back(v.real(i, 0), v.real(i, 1), v.real(i, 2));
  std::vector<Tet_mesh::Cell> cells(t.rows());
  for(std::size_t c = 0; c < t.rows(); ++c)
    for(std::size_t k = 0; k < 4; ++k)
    {
      cells[c][k] = t.index(c, k);
      for(std::size_t j = 0; j < k; ++j)
        if(cells[c][j] == cells[c][k])
          throw py::value_error("T row " + std::to_string(c) + " uses vertex " + std::to_string(cells[c][k]) + " twice");
    }
  Tet_mesh mesh(std::move(points), std::move(cells));
  std::unique_ptr<Session> s;
  dispatch_energy(ARAP::Volume_energies(), o.energy, [&](auto tag) {
    s = std::make_unique<Front_session<Volume_owner<decltype(tag)>>>(o, std::move(weights), std::move(mesh));
  });
  return s;
}

struct Volume_handle : Session_handle
{};

#if defined(ARAP_TETGEN_ENABLED)
typedef CGAL::Exact_predicates_inexact_constructions_kernel::Point_3 Exact_point;
typedef CGAL::Surface_mesh<Exact_point> Exact_mesh;
typedef Exact_mesh::Vertex_index Exact_vertex;

// The surface over exact predicates, which the self-intersection check before TetGen needs (with
// Simple_cartesian's, near-coplanar faces read as intersecting); same vertices and faces in the same
// order as arap_deform's copy.
Exact_mesh exact_surface(py::handle V, py::handle F, bool repair = false)
{
  const Checked_array v = Checked_array(V, "V").points();
  const Checked_array f = Checked_array(F, "F").index_rows(v.rows(), 3, false);
  std::vector<std::size_t> original;
  const Mesh mesh = make_surface_mesh(v, f, repair, &original);
  if(original.size() > v.rows())
    throw py::value_error("F has vertices where separate sheets of faces meet, which TetGen does not mesh (arap_deform "
                          "deforms such a surface through its alpha wrap, which the module does not offer); deform it "
                          "with arap.deform");
  Exact_mesh surface;
  surface.reserve(num_vertices(mesh), num_edges(mesh), num_faces(mesh));
  for(Vertex u : vertices(mesh))
    surface.add_vertex(Exact_point(mesh.point(u).x(), mesh.point(u).y(), mesh.point(u).z()));
  for(Mesh::Face_index face : faces(mesh))
  {
    std::vector<Exact_vertex> corners;
    for(Vertex u : CGAL::vertices_around_face(mesh.halfedge(face), mesh))
      corners.push_back(Exact_vertex(static_cast<Exact_mesh::size_type>(std::size_t(u))));
    if(surface.add_face(corners) == Exact_mesh::null_face())
      throw std::runtime_error("cannot copy face " + std::to_string(std::size_t(face)) + " to the exact surface");
  }
  return surface;
}

// ValueError for a surface that bounds no volume, RuntimeError when TetGen fails on a valid one.
[[noreturn]] void raise_tetrahedralization(const ARAP::Tetrahedralization_error& e)
{
  if(e.reason() == ARAP::Tetrahedralization_error::tetgen_failed)
    throw std::runtime_error(e.what());
  throw py::value_error(e.what());
}

// The one-off function's point handles on faces, checked as the arrays of arap.deform (the faces'
// being triangles is checked by the library, whose std::invalid_argument is a ValueError).
std::vector<ARAP::IO::Point_handle> point_handle_arguments(std::size_t faces, py::handle elements, py::handle b,
                                                           py::handle targets, py::handle weights)
{
  std::vector<ARAP::IO::Point_handle> points;
  if(elements.is_none())
  {
    for(const auto& [given, name] : {std::pair<py::handle, const char*>{b, "point_barycentric"},
                                     {targets, "point_targets"}, {weights, "point_weights"}})
      if(!given.is_none())
        throw py::value_error(std::string(name) + " is given without point_faces");
    return points;
  }
  if(b.is_none() || targets.is_none() || weights.is_none())
    throw py::value_error("point_faces needs point_barycentric, point_targets and point_weights");
  const Checked_array e = Checked_array(elements, "point_faces").indices(faces);
  const Checked_array bc = barycentric_argument(b, e.rows(), 3, "point_barycentric");
  const Checked_array w = weight_argument(weights, e.rows(), "point_weights");
  const Checked_array t = Checked_array(targets, "point_targets").points(e.rows());
  for(std::size_t i = 0; i < e.rows(); ++i)
    points.push_back(ARAP::IO::Point_handle{e.index(i), {bc.real(i, 0), bc.real(i, 1), bc.real(i, 2)},
                                            {t.real(i, 0), t.real(i, 1), t.real(i, 2)}, w.real(i)});
  return points;
}
#endif

} // namespace

void bind_volume(py::module_& m)
{
  const std::string energies = energy_names(ARAP::Volume_energies());
  py::class_<Volume_handle> c(m, "VolumeDeformation",
                              ("ARAP::Volume_deformation_3 over the tetrahedral mesh (TV, T), with the methods of "
                               "SurfaceDeformation. Energies: " +
                               energies + ".")
                                .c_str());
  c.def(py::init([](py::handle TV, py::handle T, const std::string& energy, double alpha, unsigned threads,
                    const std::string& sr_update, const std::string& negative_weights, py::handle rigidity) {
          Volume_handle h;
          h.session = make_session(make_options(energy, alpha, threads, sr_update, negative_weights), TV, T, rigidity);
          return h;
        }),
        py::arg("TV"), py::arg("T"), py::kw_only(), py::arg("energy") = std::string(ARAP::Default_volume_energy::name()), py::arg("alpha") = ARAP::default_sr_alpha,
        py::arg("threads") = 0u, py::arg("sr_update") = "jacobi", py::arg("negative_weights") = "keep",
        py::arg("rigidity") = py::none(),
        "TV: (n, 3) vertex positions; T: (m, 4) vertex indices of the tetrahedra. Both are copied in. rigidity: "
        "the weights >= 0 of the energy's cells, (n,) per vertex, or (m,) per tetrahedron for tet-elements (None: "
        "1 everywhere, nothing scaled). insert_points() takes tetrahedra and (k, 4) barycentric coordinates.");
  add_session_methods(c);

#if defined(ARAP_TETGEN_ENABLED)
  m.def(
    "tetrahedralize",
    [](py::handle V, py::handle F, py::object switches) {
      const Exact_mesh surface = exact_surface(V, F);
      const std::string s = switches.is_none() ? std::string() : switches.cast<std::string>();
      ARAP::Tetrahedral_mesh_3<Point> out;
      try
      {
        py::gil_scoped_release release;
        if(s.empty())
          ARAP::tetrahedralize(surface, out);
        else
          ARAP::tetrahedralize(surface, out, ARAP::parameters::tetgen_switches(s));
      }
      catch(const ARAP::Tetrahedralization_error& e)
      {
        raise_tetrahedralization(e);
      }
      py::array_t<double> TV({py::ssize_t(out.number_of_vertices()), py::ssize_t(3)});
      for(std::size_t i = 0; i < out.number_of_vertices(); ++i)
        for(int k = 0; k < 3; ++k)
          TV.mutable_at(i, k) = out.points()[i][k];
      py::array_t<std::int64_t> T({py::ssize_t(out.number_of_cells()), py::ssize_t(4)});
      for(std::size_t i = 0; i < out.number_of_cells(); ++i)
        for(int k = 0; k < 4; ++k)
          T.mutable_at(i, k) = std::int64_t(out.cells()[i][std::size_t(k)]);
      return py::make_tuple(TV, T);
    },
    py::arg("V"), py::arg("F"), py::arg("switches") = py::none(),
    "TetGen's tetrahedral mesh (TV, T) of the inside of the closed triangle surface (V, F), as "
    "ARAP::tetrahedralize: TV[:len(V)] is V, then the Steiner points. switches: TetGen's (None: the "
    "library's default). ValueError if the surface bounds no volume.");

  m.def(
    "deform_through_volume",
    [](py::handle V, py::handle F, py::handle roi, py::handle controls, py::handle targets, const std::string& energy,
       unsigned iterations, const py::object& tolerance, const py::object& converge_to,
       const std::string& acceleration, double alpha, unsigned threads, const std::string& sr_update,
       const std::string& negative_weights, py::object switches, bool record_energy, bool return_report,
       py::handle rigidity, py::handle soft_controls, py::handle point_faces, py::handle point_barycentric,
       py::handle point_targets, py::handle point_weights, bool repair) -> py::object {
      const Options o = make_options(energy, alpha, threads, sr_update, negative_weights);
      const Stop_rule rule = make_stop_rule(tolerance, converge_to);
      const ARAP::Acceleration a = acceleration_argument(acceleration);
      const Checked_array v = Checked_array(V, "V").points();
      const Checked_array r = Checked_array(roi, "roi").indices(v.rows());
      const Checked_array c = Checked_array(controls, "controls").indices(v.rows());
      const Checked_array t = Checked_array(targets, "targets").points(c.rows());
      const std::vector<double> weights = rigidity_argument(rigidity, v.rows(), "rigidity");
      std::vector<double> soft;
      if(!soft_controls.is_none())
      {
        const Checked_array w = weight_argument(soft_controls, c.rows(), "soft_controls");
        for(std::size_t i = 0; i < c.rows(); ++i)
          soft.push_back(w.real(i));
      }
      Exact_mesh surface = exact_surface(V, F, repair);
      const std::vector<ARAP::IO::Point_handle> points =
        point_handle_arguments(num_faces(surface), point_faces, point_barycentric, point_targets, point_weights);
      std::vector<Exact_vertex> roi_vertices, control_vertices;
      std::vector<Exact_point> target_points;
      for(std::size_t i = 0; i < r.rows(); ++i)
        roi_vertices.push_back(Exact_vertex(static_cast<Exact_mesh::size_type>(r.index(i))));
      for(std::size_t i = 0; i < c.rows(); ++i)
      {
        control_vertices.push_back(Exact_vertex(static_cast<Exact_mesh::size_type>(c.index(i))));
        target_points.push_back(Exact_point(t.real(i, 0), t.real(i, 1), t.real(i, 2)));
      }
      const std::string s = switches.is_none() ? std::string() : switches.cast<std::string>();
      const auto np = ARAP::parameters::tetgen_switches(
        s, ARAP::parameters::record_energy(
             record_energy,
             ARAP::parameters::threads(
               o.threads,
               ARAP::parameters::sr_alpha(
                 o.alpha, ARAP::parameters::smooth_rotation_update(
                            o.sr_update, ARAP::parameters::acceleration(
                                           a, ARAP::parameters::negative_weights(
                                                o.negative_weights,
                                                ARAP::parameters::converge_to(
                                                  rule.converge_to,
                                                  ARAP::parameters::tolerance(
                                                    rule.tolerance,
                                                    CGAL::parameters::number_of_iterations(iterations))))))))));
      ARAP::Through_volume_report through;
      // The handle energies as arap_deform passes them (run_volume.cpp): soft weights and points always
      // (empty: none), the rigidity map only when given.
      const auto handle_np = ARAP::parameters::point_handles(points, ARAP::parameters::soft_controls(soft, np));
      try
      {
        dispatch_energy(ARAP::Volume_energies(), o.energy, [&](auto tag) {
          py::gil_scoped_release release;
          if(weights.empty())
            through = ARAP::deform_surface_through_volume<decltype(tag)>(surface, roi_vertices, control_vertices,
                                                                          target_points, handle_np);
          else
            through = ARAP::deform_surface_through_volume<decltype(tag)>(
              surface, roi_vertices, control_vertices, target_points,
              ARAP::parameters::cell_weight_map(CGAL::make_property_map(weights), handle_np));
        });
      }
      catch(const ARAP::Tetrahedralization_error& e)
      {
        raise_tetrahedralization(e);
      }
      catch(const ARAP::Deformation_error& e)
      {
        ARAP::Deformation_report failure;
        failure.status = e.status();
        failure.message = e.what();
        raise_failure(failure, "deformation through the volume");
      }
      py::array_t<double> out({py::ssize_t(num_vertices(surface)), py::ssize_t(3)});
      for(Exact_vertex u : vertices(surface))
        for(int k = 0; k < 3; ++k)
          out.mutable_at(py::ssize_t(std::size_t(u)), k) = surface.point(u)[k];
      if(!return_report)
        return std::move(out);
      Report report;
      report.energy = o.energy;
      report.accelerate = ARAP::option_name(ARAP::acceleration_names(), a);
      report.max_iterations = iterations;
      report.set_rule(rule);
      report.set_run(through.run);
      report.factorization = through.factorization;
      report.weights = through.weights;
      report.preprocess_seconds = through.preprocess_seconds;
      report.deform_seconds = through.deform_seconds;
      report.tet_vertices = through.meshing.vertices;
      report.tets = through.meshing.cells;
      report.tetgen_switches = through.meshing.switches;
      report.tetgen_seconds = through.meshing.seconds;
      return py::make_tuple(out, report);
    },
    py::arg("V"), py::arg("F"), py::arg("roi"), py::arg("controls"), py::arg("targets"), py::kw_only(),
    py::arg("energy") = std::string(ARAP::Default_volume_energy::name()), py::arg("iterations") = ARAP::to_the_answer_policy.iterations, py::arg("tolerance") = py::none(),
    py::arg("converge_to") = py::none(), py::arg("acceleration") = ARAP::option_name(ARAP::acceleration_names(), ARAP::to_the_answer_policy.acceleration), py::arg("alpha") = ARAP::default_sr_alpha, py::arg("threads") = 0u,
    py::arg("sr_update") = "jacobi", py::arg("negative_weights") = "keep", py::arg("switches") = py::none(),
    py::arg("record_energy") = true, py::arg("return_report") = false, py::arg("rigidity") = py::none(),
    py::arg("soft_controls") = py::none(), py::arg("point_faces") = py::none(), py::arg("point_barycentric") = py::none(),
    py::arg("point_targets") = py::none(), py::arg("point_weights") = py::none(), py::arg("repair") = true,
    ("The closed surface (V, F) deformed as the boundary of its inside, as "
     "ARAP::deform_surface_through_volume and arap_deform with a volume energy: TetGen meshes the inside, "
     "roi are the free surface vertices (the interior is free), controls go to targets. Returns the new "
     "surface positions (n, 3) (and the Report with return_report=True). rigidity (per surface vertex: the "
     "inside takes the nearest surface vertex's along the solid's edges, a tetrahedron the mean of its corners'), "
     "soft_controls and point_faces, point_barycentric, point_targets, point_weights (points of triangle faces, "
     "which are points of the solid) as arap.deform's; repair turns faces to agree, and refuses vertices where "
     "sheets meet (TetGen cannot mesh them). Energies: " +
     energies + ".")
      .c_str());
#endif
}

} // namespace arap_python
