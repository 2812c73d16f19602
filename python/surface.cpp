// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

// arap.SurfaceDeformation and arap.deform: ARAP::Surface_deformation_3 over the surface of V and F,
// as arap_deform runs it (examples/arap_deform/run_surface.cpp).

#include "bindings.h"
#include "session_binding.h"
#include "surface_mesh.h"

#include <ARAP/Surface_deformation_3.h>
#include <ARAP/Energies/Surface_energy_tags.h>

#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>

#include <boost/range/adaptor/transformed.hpp>
#include <boost/range/irange.hpp>

#include <vector>

namespace arap_python {

Mesh make_surface_mesh(const Checked_array& V, const Checked_array& F)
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
    throw py::value_error(F.name() + " does not make a surface: an edge has more than two faces, a vertex is "
                          "non-manifold, or neighbouring faces disagree in orientation; repair the mesh first");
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
  explicit Surface_owner(Mesh&& mesh) : m_mesh(std::move(mesh)) {}

protected:
  Mesh& mesh() { return m_mesh; }
  std::size_t size() const { return num_vertices(m_mesh); }
  static Vertex vertex(std::size_t i) { return Vertex(static_cast<Mesh::size_type>(i)); }
  static Point point(double x, double y, double z) { return Point(x, y, z); }
  const Point& position(std::size_t v) const { return m_mesh.point(vertex(v)); }

private:
  Mesh m_mesh;
};

std::unique_ptr<Session> make_session(const Options& o, py::handle V, py::handle F)
{
  const Checked_array v = Checked_array(V, "V").points();
  const Checked_array f = Checked_array(F, "F").index_rows(v.rows(), 3, false);
  Mesh mesh = make_surface_mesh(v, f);
  std::unique_ptr<Session> s;
  dispatch_energy(ARAP::Surface_energies(), o.energy, [&](auto tag) {
    s = std::make_unique<Front_session<Surface_owner<decltype(tag)>>>(o, std::move(mesh));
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
                    const std::string& sr_update, const std::string& negative_weights) {
          Surface_handle h;
          h.session = make_session(make_options(energy, alpha, threads, sr_update, negative_weights), V, F);
          return h;
        }),
        py::arg("V"), py::arg("F"), py::kw_only(), py::arg("energy") = std::string(ARAP::Default_surface_energy::name()), py::arg("alpha") = ARAP::default_sr_alpha,
        py::arg("threads") = 0u, py::arg("sr_update") = "jacobi", py::arg("negative_weights") = "keep",
        "V: (n, 3) vertex positions; F: (m, 3) (or (m, k)) vertex indices of the faces. Both are copied in.");
  add_session_methods(c);

  m.def(
    "deform",
    [](py::handle V, py::handle F, py::handle roi, py::handle controls, py::handle targets, const std::string& energy,
       unsigned iterations, const py::object& tolerance, const py::object& converge_to,
       const std::string& acceleration, double alpha, unsigned threads, const std::string& sr_update,
       const std::string& negative_weights, bool record_energy, bool return_report) -> py::object {
      const Options o = make_options(energy, alpha, threads, sr_update, negative_weights);
      const Stop_rule rule = make_stop_rule(tolerance, converge_to);
      const ARAP::Acceleration a = acceleration_argument(acceleration);
      const Checked_array v = Checked_array(V, "V").points();
      const Checked_array r = Checked_array(roi, "roi").indices(v.rows());
      const Checked_array c = Checked_array(controls, "controls").indices(v.rows());
      const Checked_array t = Checked_array(targets, "targets").points(c.rows());
      std::unique_ptr<Session> s = make_session(o, V, F);
      s->insert_roi(r);
      s->insert_controls(c);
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
    py::arg("return_report") = false,
    ("One deformation of the surface (V, F), as ARAP::deform_surface and arap_deform: roi free, controls moved "
     "to targets ((len(controls), 3)), the vertices around the region fixed. Returns the new positions (n, 3) "
     "(and the Report with return_report=True); the inputs are not changed. Energies: " +
     energies + ".")
      .c_str());
}

} // namespace arap_python
