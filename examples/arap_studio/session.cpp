// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#include "session.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

namespace arap_studio {

namespace {

Protocol_error refused(const std::string& message)
{
  return Protocol_error{message, "", std::nullopt};
}

} // namespace

void Session::start(const std::vector<double>& rest, std::vector<char> interior)
{
  const std::size_t n = rest.size() / 3;
  m_rest = rest;
  m_current = rest;
  m_codes.assign(n, code_fixed);
  codes_changed();
  m_interior = std::move(interior);
  m_interior.resize(n, 0);
  m_origins.assign(n, Vec3{0, 0, 0});
  m_matrices.clear();
  m_undo.clear();
  m_redo.clear();
  m_open_step.clear();
}

std::vector<std::uint32_t> Session::reported_codes() const
{
  const bool any_roi = roi_count() > 0;
  std::vector<std::uint32_t> codes(m_codes.begin(), m_codes.end());
  for(std::size_t v = 0; v < codes.size(); ++v)
    if(m_interior[v])
      codes[v] = any_roi ? code_roi : code_fixed;
  return codes;
}

std::size_t Session::roi_count() const
{
  return std::size_t(std::count_if(m_codes.begin(), m_codes.end(), [](std::uint8_t c) { return c != code_fixed; }));
}

std::size_t Session::control_count() const
{
  return std::size_t(std::count_if(m_codes.begin(), m_codes.end(), [](std::uint8_t c) { return c >= code_control; }));
}

Vec3 Session::center(std::size_t g) const
{
  Vec3 sum{0, 0, 0};
  std::size_t count = 0;
  for(std::size_t v = 0; v < m_codes.size(); ++v)
    if(m_codes[v] == code_control + g)
    {
      for(int k = 0; k < 3; ++k)
        sum[std::size_t(k)] += m_origins[v][std::size_t(k)];
      ++count;
    }
  if(count > 0)
    for(double& x : sum)
      x /= double(count);
  return sum;
}

Session::Snapshot Session::snapshot() const
{
  Snapshot s;
  s.codes = m_codes;
  s.matrices = m_matrices;
  for(std::size_t v = 0; v < m_codes.size(); ++v)
    if(m_codes[v] >= code_control)
      s.origins.push_back({std::uint32_t(v), m_origins[v]});
  return s;
}

void Session::restore(const Snapshot& s)
{
  m_codes = s.codes;
  codes_changed();
  m_matrices = s.matrices;
  for(const auto& [v, o] : s.origins)
    m_origins[v] = o;
}

void Session::begin_step(const std::string& key)
{
  if(!key.empty() && key == m_open_step)
    return;
  m_undo.push_back(snapshot());
  if(m_undo.size() > max_undo)
    m_undo.erase(m_undo.begin());
  m_redo.clear();
  m_open_step = key;
}

void Session::bake(std::size_t g)
{
  for(std::size_t v = 0; v < m_codes.size(); ++v)
    if(m_codes[v] == code_control + g)
      m_origins[v] = transform_point(m_matrices[g], m_origins[v]);
  m_matrices[g] = identity_matrix();
}

void Session::check_vertices(const std::vector<std::uint32_t>& vertices) const
{
  for(std::uint32_t v : vertices)
    if(v >= m_codes.size())
      throw refused("vertex " + std::to_string(v) + " does not exist: the mesh has " + std::to_string(m_codes.size()) +
                    " vertices");
    else if(m_interior[v])
      throw refused("vertex " + std::to_string(v) + " is inside the tetrahedral mesh; paint its boundary vertices");
}

bool Session::select(const std::string& mode, const std::vector<std::uint32_t>& vertices, std::size_t group,
                     std::optional<std::int64_t> stroke)
{
  check_vertices(vertices);
  if(mode == "control" && group > m_matrices.size())
    throw refused("group " + std::to_string(group) + " does not exist: there are " + std::to_string(m_matrices.size()) +
                  " groups (" + std::to_string(m_matrices.size()) + " makes a new one)");
  if(mode == "control" && group == m_matrices.size() && group >= max_groups)
    throw refused("at most " + std::to_string(max_groups) + " groups");
  if(mode != "roi" && mode != "control" && mode != "erase")
    throw refused("unknown mode " + mode);
  const std::uint8_t wanted = mode == "roi" ? code_roi : mode == "control" ? std::uint8_t(code_control + group) : code_fixed;
  bool changes = false;
  for(std::uint32_t v : vertices)
    if(mode == "roi" ? m_codes[v] == code_fixed : m_codes[v] != wanted)
      changes = true;
  const bool new_group = mode == "control" && group == m_matrices.size();
  if(!changes && !new_group)
    return false;
  begin_step(stroke ? "select " + std::to_string(*stroke) : std::string());
  if(new_group)
    m_matrices.push_back(identity_matrix());
  // Every group that gains or loses a member is baked first: its matrix becomes the identity with
  // nothing moving, and the new members start where they are.
  std::vector<char> touched(m_matrices.size(), 0);
  for(std::uint32_t v : vertices)
  {
    if(m_codes[v] >= code_control && m_codes[v] != wanted && mode != "roi")
      touched[m_codes[v] - code_control] = 1;
    if(mode == "control")
      touched[group] = 1;
  }
  for(std::size_t g = 0; g < touched.size(); ++g)
    if(touched[g])
      bake(g);
  for(std::uint32_t v : vertices)
  {
    if(mode == "roi")
    {
      if(m_codes[v] == code_fixed)
        m_codes[v] = code_roi;
      continue;
    }
    if(mode == "control" && m_codes[v] != wanted)
      m_origins[v] = current_of(v);
    m_codes[v] = wanted;
  }
  codes_changed();
  return true;
}

bool Session::select_all_roi()
{
  if(std::none_of(m_codes.begin(), m_codes.end(), [](std::uint8_t c) { return c == code_fixed; }))
    return false;
  begin_step(std::string());
  for(std::size_t v = 0; v < m_codes.size(); ++v)
    if(m_codes[v] == code_fixed && !m_interior[v])
      m_codes[v] = code_roi;
  codes_changed();
  return true;
}

bool Session::clear_selection()
{
  if(roi_count() == 0 && m_matrices.empty())
    return false;
  begin_step(std::string());
  std::fill(m_codes.begin(), m_codes.end(), code_fixed);
  codes_changed();
  m_matrices.clear();
  return true;
}

void Session::new_group()
{
  if(m_matrices.size() >= max_groups)
    throw refused("at most " + std::to_string(max_groups) + " groups");
  begin_step(std::string());
  m_matrices.push_back(identity_matrix());
}

bool Session::delete_group(std::size_t group)
{
  if(group >= m_matrices.size())
    throw refused("group " + std::to_string(group) + " does not exist: there are " + std::to_string(m_matrices.size()) +
                  " groups");
  begin_step(std::string());
  bool changed = false;
  for(std::uint8_t& c : m_codes)
    if(c == code_control + group)
    {
      c = code_roi;
      changed = true;
    }
    else if(c > code_control + group)
      --c;
  codes_changed();
  m_matrices.erase(m_matrices.begin() + std::ptrdiff_t(group));
  return changed;
}

void Session::transform(std::size_t group, const std::array<double, 16>& m, bool end, double diagonal,
                        const Vec3& center)
{
  if(group >= m_matrices.size())
    throw refused("group " + std::to_string(group) + " does not exist: there are " + std::to_string(m_matrices.size()) +
                  " groups");
  const double bound = 1000 * diagonal;
  for(std::uint32_t v : controls())
    if(m_codes[v] == code_control + group)
    {
      const Vec3 t = transform_point(m, m_origins[v]);
      const double d = std::sqrt((t[0] - center[0]) * (t[0] - center[0]) + (t[1] - center[1]) * (t[1] - center[1]) +
                                 (t[2] - center[2]) * (t[2] - center[2]));
      if(!std::isfinite(d) || d > bound)
        throw refused("the matrix takes vertex " + std::to_string(v) + " of group " + std::to_string(group) +
                      " farther than 1000 bounding-box diagonals from the mesh");
    }
  begin_step("transform " + std::to_string(group));
  m_matrices[group] = m;
  if(end)
    m_open_step.clear();
}

void Session::load_selection(const std::vector<std::uint8_t>& statuses)
{
  if(statuses.size() != m_codes.size())
    throw refused("the selection has " + std::to_string(statuses.size()) + " statuses for " +
                  std::to_string(m_codes.size()) + " vertices");
  begin_step(std::string());
  m_matrices.clear();
  bool controls = false;
  for(std::size_t v = 0; v < statuses.size(); ++v)
  {
    const std::uint8_t s = m_interior[v] ? code_fixed : statuses[v];
    m_codes[v] = s >= code_control ? code_control : s;
    if(s >= code_control)
    {
      controls = true;
      m_origins[v] = current_of(v);
    }
  }
  codes_changed();
  if(controls)
    m_matrices.push_back(identity_matrix());
}

void Session::reset()
{
  begin_step(std::string());
  for(std::size_t g = 0; g < m_matrices.size(); ++g)
    m_matrices[g] = identity_matrix();
  for(std::size_t v = 0; v < m_codes.size(); ++v)
    m_origins[v] = rest_of(v);
  m_current = m_rest;
  m_open_step.clear();
}

void Session::overwrite_initial_geometry()
{
  for(std::size_t g = 0; g < m_matrices.size(); ++g)
    bake(g);
  m_rest = m_current;
  m_undo.clear();
  m_redo.clear();
  m_open_step.clear();
}

bool Session::undo()
{
  if(m_undo.empty())
    return false;
  m_redo.push_back(snapshot());
  restore(m_undo.back());
  m_undo.pop_back();
  m_open_step.clear();
  return true;
}

bool Session::redo()
{
  if(m_redo.empty())
    return false;
  m_undo.push_back(snapshot());
  restore(m_redo.back());
  m_redo.pop_back();
  m_open_step.clear();
  return true;
}

std::vector<std::uint32_t> Session::roi_vertices() const
{
  std::vector<std::uint32_t> roi;
  const bool any = roi_count() > 0;
  for(std::size_t v = 0; v < m_codes.size(); ++v)
    if(m_codes[v] == code_roi || (any && m_interior[v]))
      roi.push_back(std::uint32_t(v));
  return roi;
}

const std::vector<std::uint32_t>& Session::controls() const
{
  if(!m_controls_valid)
  {
    m_controls.clear();
    for(std::size_t v = 0; v < m_codes.size(); ++v)
      if(m_codes[v] >= code_control)
        m_controls.push_back(std::uint32_t(v));
    m_controls_valid = true;
  }
  return m_controls;
}

std::vector<std::uint32_t> Session::control_vertices() const
{
  return controls();
}

std::vector<Vec3> Session::targets() const
{
  std::vector<Vec3> t;
  t.reserve(controls().size());
  for(std::uint32_t v : controls())
    t.push_back(transform_point(m_matrices[m_codes[v] - code_control], m_origins[v]));
  return t;
}

std::optional<std::array<double, 16>> Session::rest_transform(std::size_t g, double tolerance) const
{
  std::vector<std::size_t> members;
  for(std::size_t v = 0; v < m_codes.size(); ++v)
    if(m_codes[v] >= code_control && (g == m_matrices.size() || m_codes[v] == code_control + g))
      members.push_back(v);
  if(members.empty())
    return std::nullopt;
  // [rest 1] X = target in the least-squares sense, X the 4x3 transpose of the affine part; the
  // minimum-norm solution also fits coplanar or collinear handles, which many matrices map alike.
  Eigen::MatrixXd a(members.size(), 4), b(members.size(), 3);
  for(std::size_t k = 0; k < members.size(); ++k)
  {
    const std::size_t v = members[k];
    const Vec3 t = transform_point(m_matrices[m_codes[v] - code_control], m_origins[v]);
    a.row(Eigen::Index(k)) << m_rest[3 * v], m_rest[3 * v + 1], m_rest[3 * v + 2], 1;
    b.row(Eigen::Index(k)) << t[0], t[1], t[2];
  }
  const Eigen::MatrixXd x = a.completeOrthogonalDecomposition().solve(b);
  if(!x.allFinite() || (a * x - b).cwiseAbs().maxCoeff() > tolerance)
    return std::nullopt;
  std::array<double, 16> m = identity_matrix();
  for(int row = 0; row < 3; ++row)
    for(int col = 0; col < 4; ++col)
      m[std::size_t(4 * col + row)] = x(col, row);
  return m;
}

} // namespace arap_studio
