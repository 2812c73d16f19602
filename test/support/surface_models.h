// The Botsch08 surface models (mesh, selection, handle targets), read once per test executable, and
// the comparisons of positions that the tests of the surface front share.
#ifndef ARAP_TEST_SURFACE_MODELS_H
#define ARAP_TEST_SURFACE_MODELS_H

#include <ARAP/IO/Botsch08.h>

#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

namespace arap_test {

typedef CGAL::Simple_cartesian<double> K;
typedef K::Point_3 Point;
typedef CGAL::Surface_mesh<Point> Mesh;
typedef boost::graph_traits<Mesh>::vertex_descriptor vertex_descriptor;

inline std::string data_path(const std::string& file) { return std::string(ARAP_DATA_DIR) + "/" + file; }

/// A Botsch08 model: its mesh, per-vertex status, and the handle targets.
struct Model
{
  std::string name;
  Mesh mesh;
  std::vector<ARAP::IO::Selection_status> selection;
  Eigen::Matrix4d transform;

  Point target(const Point& p) const
  {
    const Eigen::Vector4d q = transform * Eigen::Vector4d(p.x(), p.y(), p.z(), 1.0);
    return Point(q[0], q[1], q[2]);
  }
  bool is_roi(std::size_t i) const { return selection[i] == ARAP::IO::Selection_status::roi; }
  bool is_control(std::size_t i) const { return selection[i] == ARAP::IO::Selection_status::control; }
};

inline Model load_model(const std::string& name)
{
  Model m;
  m.name = name;
  const std::string base = data_path("botsch08/" + name);
  if(!CGAL::IO::read_polygon_mesh(base + ".off", m.mesh))
    throw std::runtime_error("cannot read " + base + ".off");
  m.selection = ARAP::IO::read_selection(base + ".sel", num_vertices(m.mesh));
  m.transform = ARAP::IO::read_transform(base + ".def");
  return m;
}

/// The models are read once per test executable.
inline const Model& model(const std::string& name)
{
  static std::vector<Model> cache;
  for(const Model& m : cache)
    if(m.name == name)
      return m;
  cache.push_back(load_model(name));
  return cache.back();
}

inline double bbox_diagonal(const Mesh& m)
{
  CGAL::Bbox_3 b;
  for(auto v : vertices(m))
    b += m.point(v).bbox();
  return std::sqrt(CGAL::square(b.xmax() - b.xmin()) + CGAL::square(b.ymax() - b.ymin()) +
                   CGAL::square(b.zmax() - b.zmin()));
}

/// Largest distance between the positions of the same vertex index in two meshes of the same size.
template <class PositionsA, class PositionsB>
double max_deviation(const PositionsA& a, const PositionsB& b)
{
  double d = 0;
  for(std::size_t i = 0; i < a.size(); ++i)
    d = (std::max)(d, std::sqrt(CGAL::squared_distance(a[i], b[i])));
  return d;
}

inline std::vector<Point> positions(const Mesh& m)
{
  std::vector<Point> p;
  for(auto v : vertices(m))
    p.push_back(m.point(v));
  return p;
}

/// Inserts the model's ROI and controls into a deformation object (ours or CGAL's) and sets the targets.
template <class Deformation>
void select(Deformation& d, const Model& model, const Mesh& mesh)
{
  for(auto v : vertices(mesh))
  {
    if(model.is_roi(v.idx()))
      d.insert_roi_vertex(v);
    if(model.is_control(v.idx()))
      d.insert_control_vertex(v);
  }
}

template <class Deformation>
void set_targets(Deformation& d, const Model& model, const Mesh& mesh)
{
  for(auto v : vertices(mesh))
    if(model.is_control(v.idx()))
      d.set_target_position(v, model.target(model.mesh.point(v)));
}

inline bool all_finite(const Mesh& m)
{
  for(auto v : vertices(m))
    for(int i = 0; i < 3; ++i)
      if(!std::isfinite(m.point(v)[i]))
        return false;
  return true;
}

/// Bitwise equality of positions (NaN included), for "the mesh is untouched" checks.
inline bool same_bits(const std::vector<Point>& a, const std::vector<Point>& b)
{
  if(a.size() != b.size())
    return false;
  for(std::size_t i = 0; i < a.size(); ++i)
    for(int k = 0; k < 3; ++k)
    {
      const double x = a[i][k], y = b[i][k];
      if(std::memcmp(&x, &y, sizeof(double)) != 0)
        return false;
    }
  return true;
}

} // namespace arap_test

#endif
