// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

// arap.SurfaceDeformation and arap.deform: ARAP::Surface_deformation_3 over the surface of V and F,
// as arap_deform runs it (examples/arap_deform/run_surface.cpp).

#include "bindings.h"
#include "session_binding.h"
#include "surface_mesh.h"

#include <ARAP/IO/Polygon_soup_repair.h>
#include <ARAP/Surface_deformation_3.h>
#include <ARAP/Energies/Surface_energy_tags.h>

#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>

#include <boost/property_map/function_property_map.hpp>
#include <boost/range/adaptor/transformed.hpp>
#include <boost/range/irange.hpp>

#include <optional>
#include <vector>

namespace arap_python {

Mesh make_surface_mesh(const Checked_array& V, const Checked_array& F, bool repair, std::vector<std::size_t>* original)
{
  std::vector<std::vector<std::size_t>> polygons(F.rows(), std::vector<std::size_t>(F.cols()));
  for(std::size_t f = 0; f < F.rows(); ++f)
    for(std::size_t k = 0; k < F.cols(); ++k)
    {
      polygons[f][k] = F.index(f, k);
      for(std::size_t j = 0; j < k; ++j)
        if(polygons[f][j] == polygons[f][k])
          throw py::value_error(F.name() + " row " + std::to_string(f) + " uses vertex " + std::to_string(polygons[f][k]) +
                                " twice");
    }
  if(!CGAL::Polygon_mesh_processing::is_polygon_soup_a_polygon_mesh(polygons))
  {
    if(!repair)
      throw py::value_error(F.name() + " does not make a surface: an edge has more than two faces, a vertex is "
                            "non-manifold, or neighbouring faces disagree in orientation; pass repair=True to repair "
                            "it as arap_deform does");
    std::vector<Point> points;
    points.reserve(V.rows());
    for(std::size_t i = 0; i < V.rows(); ++i)
      points.emplace_back(V.real(i, 0), V.real(i, 1), V.real(i, 2));
    const ARAP::IO::Soup_repair r = ARAP::IO::repair_polygon_soup(points, polygons);
    Mesh mesh;
    CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, polygons, mesh);
    if(num_vertices(mesh) != points.size() || num_faces(mesh) != F.rows())
      throw py::value_error(F.name() + " does not make a surface even repaired (" + std::to_string(num_faces(mesh)) +
                            " of " + std::to_string(F.rows()) + " faces could be connected)");
    if(original)
      *original = r.original;
    return mesh;
  }
  // The points straight from the array into the mesh: no intermediate copy.
  const auto points = boost::irange(std::size_t(0), V.rows()) | boost::adaptors::transformed([&V](std::size_t i) {
                        return Point(V.real(i, 0), V.real(i, 1), V.real(i, 2));
                      });
  Mesh mesh;
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, polygons, mesh);
  if(num_vertices(mesh) != V.rows() || num_faces(mesh) != F.rows())
    throw py::value_error(F.name() + " does not make a surface (" + std::to_string(num_faces(mesh)) + " of " +
                          std::to_string(F.rows()) + " faces could be connected); repair the mesh first");
  return mesh;
}

namespace {

template <class Tag>
class Surface_owner
{
public:
  typedef ARAP::Surface_deformation_3<Mesh, Tag> Front;
  Surface_owner(Mesh&& mesh, std::size_t input_vertices, std::vector<std::size_t> original)
    : m_mesh(std::move(mesh)), m_input_vertices(input_vertices), m_original(std::move(original))
  {}

protected:
  static constexpr std::size_t element_corners = 3;

  // The front, as arap_deform's make_front() makes it: the copy map of a repair, the rigidity weights.
  template <class NamedParameters>
  void make_front(std::optional<Front>& front, const NamedParameters& np, const std::vector<double>& rigidity)
  {
    auto emplace = [&](const auto& parameters) {
      if(rigidity.empty())
        front.emplace(m_mesh, parameters);
      else
        front.emplace(m_mesh, ARAP::parameters::cell_weight_map(CGAL::make_property_map(rigidity), parameters));
    };
    if(m_original.empty())
      return emplace(np);
    const std::vector<std::size_t>& original = m_original;
    auto copy_of = [&original](Vertex v) { return Vertex(static_cast<Mesh::size_type>(original[v.idx()])); };
    emplace(ARAP::parameters::vertex_copy_map(boost::make_function_property_map<Vertex>(copy_of), np));
  }
  Mesh& mesh() { return m_mesh; }
  std::size_t size() const { return m_input_vertices; }
  const std::vector<std::size_t>& original() const { return m_original; }
  static Vertex vertex(std::size_t i) { return Vertex(static_cast<Mesh::size_type>(i)); }
  static Point point(double x, double y, double z) { return Point(x, y, z); }
  const Point& position(std::size_t v) const { return m_mesh.point(vertex(v)); }

  std::size_t num_elements() const { return num_faces(m_mesh); }
  void check_element(std::size_t f, const std::string& argument, std::size_t row) const
  {
    const std::size_t degree = m_mesh.degree(Mesh::Face_index(static_cast<Mesh::size_type>(f)));
    if(degree != 3)
      throw py::value_error(argument + " row " + std::to_string(row) + ": face " + std::to_string(f) + " has " +
                            std::to_string(degree) + " vertices; point handles lie on triangle faces");
  }
  static std::size_t insert_point(Front& front, std::size_t f, const Checked_array& b, std::size_t row, double weight)
  {
    return front.insert_soft_control_point(Mesh::Face_index(static_cast<Mesh::size_type>(f)),
                                           {b.real(row, 0), b.real(row, 1), b.real(row, 2)}, weight);
  }

private:
  Mesh m_mesh;
  std::size_t m_input_vertices;
  std::vector<std::size_t> m_original;
};

std::unique_ptr<Session> make_session(const Options& o, py::handle V, py::handle F, py::handle rigidity, bool repair)
{
  const Checked_array v = Checked_array(V, "V").points();
  const Checked_array f = Checked_array(F, "F").index_rows(v.rows(), 3, false);
  std::vector<double> weights = rigidity_argument(rigidity, v.rows(), "rigidity");
  std::vector<std::size_t> original;
  Mesh mesh = make_surface_mesh(v, f, repair, &original);
  // A copy has its vertex's weight, as in arap_deform.
  for(std::size_t c = v.rows(); !weights.empty() && c < original.size(); ++c)
    weights.push_back(weights[original[c]]);
  std::unique_ptr<Session> s;
  dispatch_energy(ARAP::Surface_energies(), o.energy, [&](auto tag) {
    s = std::make_unique<Front_session<Surface_owner<decltype(tag)>>>(o, std::move(weights), std::move(mesh), v.rows(),
                                                                       std::move(original));
  });
  return s;
}

struct Surface_handle : Session_handle
{};

} // namespace

void bind_surface(py::module_& m)
{
  const std::string energies = energy_names(ARAP::Surface_energies());
  py::class_<Surface_handle> c(m, "SurfaceDeformation",
                               ("ARAP::Surface_deformation_3 over the triangle surface (V, F): insert the region of "
                                "interest and the controls, preprocess() once, then set_targets() and deform() per "
                                "frame. Energies: " +
                                energies + ".")
                                 .c_str());
  c.def(py::init([](py::handle V, py::handle F, const std::string& energy, double alpha, unsigned threads,
                    const std::string& sr_update, const std::string& negative_weights, py::handle rigidity,
                    bool repair) {
          Surface_handle h;
          h.session =
            make_session(make_options(energy, alpha, threads, sr_update, negative_weights), V, F, rigidity, repair);
          return h;
        }),
        py::arg("V"), py::arg("F"), py::kw_only(), py::arg("energy") = std::string(ARAP::Default_surface_energy::name()), py::arg("alpha") = ARAP::default_sr_alpha,
        py::arg("threads") = 0u, py::arg("sr_update") = "jacobi", py::arg("negative_weights") = "keep",
        py::arg("rigidity") = py::none(), py::arg("repair") = true,
        "V: (n, 3) vertex positions; F: (m, 3) (or (m, k)) vertex indices of the faces. Both are copied in. "
        "rigidity: (n,) weights >= 0 of the vertices' cells (None: 1 everywhere, nothing scaled). repair: faces "
        "that are not a mesh as they are (non-manifold vertices or edges, inconsistent orientations) are repaired "
        "as arap_deform repairs them (copies of the vertices where sheets meet, which follow their vertex); with "
        "repair=False they are a ValueError. Indices and positions stay those of V.");
  add_session_methods(c);

  m.def(
    "deform",
    [](py::handle V, py::handle F, py::handle roi, py::handle controls, py::handle targets, const std::string& energy,
       unsigned iterations, const py::object& tolerance, const py::object& converge_to,
       const std::string& acceleration, double alpha, unsigned threads, const std::string& sr_update,
       const std::string& negative_weights, bool record_energy, bool return_report, py::handle rigidity,
       py::handle soft_controls, py::handle point_faces, py::handle point_barycentric, py::handle point_targets,
       py::handle point_weights, bool repair) -> py::object {
      const Options o = make_options(energy, alpha, threads, sr_update, negative_weights);
      const Stop_rule rule = make_stop_rule(tolerance, converge_to);
      const ARAP::Acceleration a = acceleration_argument(acceleration);
      const Checked_array v = Checked_array(V, "V").points();
      const Checked_array r = Checked_array(roi, "roi").indices(v.rows());
      const Checked_array c = Checked_array(controls, "controls").indices(v.rows());
      const Checked_array t = Checked_array(targets, "targets").points(c.rows());
      std::optional<Checked_array> soft;
      if(!soft_controls.is_none())
        soft.emplace(weight_argument(soft_controls, c.rows(), "soft_controls"));
      std::unique_ptr<Session> s = make_session(o, V, F, rigidity, repair);
      s->insert_roi(r);
      if(soft)
        s->insert_soft_controls(c, *soft);
      else
        s->insert_controls(c);
      insert_point_arguments(*s, point_faces, point_barycentric, point_targets, point_weights, "point_faces");
      const Report pre = s->preprocess();
      s->set_targets(c, t);
      Report report = s->deform(iterations, rule, a, record_energy);
      report.preprocess_seconds = pre.preprocess_seconds;
      py::array_t<double> out({py::ssize_t(s->num_vertices()), py::ssize_t(3)});
      s->copy_positions(out.mutable_data());
      if(return_report)
        return py::make_tuple(out, report);
      return std::move(out);
    },
    py::arg("V"), py::arg("F"), py::arg("roi"), py::arg("controls"), py::arg("targets"), py::kw_only(),
    py::arg("energy") = std::string(ARAP::Default_surface_energy::name()), py::arg("iterations") = ARAP::to_the_answer_policy.iterations, py::arg("tolerance") = py::none(),
    py::arg("converge_to") = py::none(), py::arg("acceleration") = ARAP::option_name(ARAP::acceleration_names(), ARAP::to_the_answer_policy.acceleration), py::arg("alpha") = ARAP::default_sr_alpha, py::arg("threads") = 0u,
    py::arg("sr_update") = "jacobi", py::arg("negative_weights") = "keep", py::arg("record_energy") = true,
    py::arg("return_report") = false, py::arg("rigidity") = py::none(), py::arg("soft_controls") = py::none(),
    py::arg("point_faces") = py::none(), py::arg("point_barycentric") = py::none(), py::arg("point_targets") = py::none(),
    py::arg("point_weights") = py::none(), py::arg("repair") = true,
    ("One deformation of the surface (V, F), as ARAP::deform_surface and arap_deform: roi free, controls moved "
     "to targets ((len(controls), 3)), the vertices around the region fixed. Returns the new positions (n, 3) "
     "(and the Report with return_report=True); the inputs are not changed. rigidity: (n,) cell weights >= 0 "
     "(arap_deform's --rigidity); soft_controls: (len(controls),) positive weights, or one number, making the "
     "controls soft (--soft-handles); point_faces (k,), point_barycentric (k, 3), point_targets (k, 3), "
     "point_weights (k,) or one number: soft handles at points of triangle faces (--point-handles); repair: "
     "as SurfaceDeformation's. Energies: " +
     energies + ".")
      .c_str());
}

} // namespace arap_python
