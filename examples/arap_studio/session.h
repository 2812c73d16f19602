// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_STUDIO_SESSION_H
#define ARAP_STUDIO_SESSION_H

// The editing state of a session (doc/studio.md): the selection codes, the control groups with their
// matrices and origins, the undo and redo stacks. It knows nothing of the deformation: it says which
// vertices are free and controls, and where the controls go. No CGAL.

#include "protocol.h"

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace arap_studio {

typedef std::array<double, 3> Vec3;

// Selection codes: 0 fixed, 1 ROI, 2 + g control of group g.
constexpr std::uint8_t code_fixed = 0;
constexpr std::uint8_t code_roi = 1;
constexpr std::uint8_t code_control = 2;

class Session
{
public:
  // A new mesh of `rest.size() / 3` vertices; `interior` marks the vertices the page does not see
  // (a tetrahedral mesh's; empty: none). Everything fixed, no group, no undo.
  void start(const std::vector<double>& rest, std::vector<char> interior);

  std::size_t vertices() const { return m_codes.size(); }
  std::size_t groups() const { return m_matrices.size(); }
  const std::vector<std::uint8_t>& codes() const { return m_codes; }
  // The codes as the page sees them: interior vertices 1 while the ROI is not empty.
  std::vector<std::uint32_t> reported_codes() const;
  const std::array<double, 16>& matrix(std::size_t g) const { return m_matrices.at(g); }
  std::size_t roi_count() const;
  std::size_t control_count() const;
  std::size_t undo_steps() const { return m_undo.size(); }
  std::size_t redo_steps() const { return m_redo.size(); }
  // Mean of group g's origins (its gizmo's place); the origin of coordinates for an empty group.
  Vec3 center(std::size_t g) const;

  // The positions the deformation last published (for the origins of new controls).
  void set_current(const std::vector<double>& xyz) { m_current = xyz; }
  const std::vector<double>& current() const { return m_current; }
  // The rest shape the deformation made with overwrite_initial_geometry().
  void set_rest(const std::vector<double>& xyz) { m_rest = xyz; }
  const std::vector<double>& rest() const { return m_rest; }

  // The requests of doc/studio.md that edit the state. Each checks its ids and groups first and
  // throws Protocol_error (`request` set by the caller), changing nothing. Each returns whether the
  // selection changed (the targets may change in any case).
  bool select(const std::string& mode, const std::vector<std::uint32_t>& vertices, std::size_t group,
              std::optional<std::int64_t> stroke);
  bool select_all_roi();
  bool clear_selection();
  void new_group();
  bool delete_group(std::size_t group);
  // `diagonal` and `center` bound the targets (1000 diagonals from the centre).
  void transform(std::size_t group, const std::array<double, 16>& m, bool end, double diagonal, const Vec3& center);
  // Statuses of a .sel (0, 1, 2) replace the selection; the controls form group 0.
  void load_selection(const std::vector<std::uint8_t>& statuses);
  // After the deformation's reset(): origins at rest, matrices the identity.
  void reset();
  // After overwrite_initial_geometry(): the current positions are the rest; clears undo and redo.
  void overwrite_initial_geometry();
  bool undo();
  bool redo();

  // The free and control vertices the deformation takes, and the control targets (same order).
  std::vector<std::uint32_t> roi_vertices() const;
  std::vector<std::uint32_t> control_vertices() const;
  std::vector<Vec3> targets() const;
  // The affine matrix that maps every control of group g (every control for g = groups()) from its
  // rest position to its target within `tolerance`, if there is one: what a .def says.
  std::optional<std::array<double, 16>> rest_transform(std::size_t g, double tolerance) const;

private:
  struct Snapshot
  {
    std::vector<std::uint8_t> codes;
    std::vector<std::pair<std::uint32_t, Vec3>> origins; // of the controls
    std::vector<std::array<double, 16>> matrices;
  };
  Snapshot snapshot() const;
  void restore(const Snapshot& s);
  // Opens an undo step unless `key` continues the open one.
  void begin_step(const std::string& key);
  // The group's members' origins become their targets, its matrix the identity.
  void bake(std::size_t g);
  Vec3 current_of(std::size_t v) const { return {m_current[3 * v], m_current[3 * v + 1], m_current[3 * v + 2]}; }
  Vec3 rest_of(std::size_t v) const { return {m_rest[3 * v], m_rest[3 * v + 1], m_rest[3 * v + 2]}; }
  void check_vertices(const std::vector<std::uint32_t>& vertices) const;
  // The controls in vertex order, kept between changes of the codes: a drag's every move reads them
  // (its check, its targets), and scanning every code for them cost a large mesh's I/O thread
  // milliseconds per move. Every write of m_codes calls codes_changed().
  const std::vector<std::uint32_t>& controls() const;
  void codes_changed() { m_controls_valid = false; }

  std::vector<std::uint8_t> m_codes;
  mutable std::vector<std::uint32_t> m_controls;
  mutable bool m_controls_valid = false;
  std::vector<char> m_interior;
  std::vector<Vec3> m_origins; // by vertex, meaningful for controls
  std::vector<std::array<double, 16>> m_matrices;
  std::vector<double> m_rest, m_current;
  std::vector<Snapshot> m_undo, m_redo;
  std::string m_open_step; // the key of the undo step that further edits of the same kind extend
};

} // namespace arap_studio

#endif // ARAP_STUDIO_SESSION_H
