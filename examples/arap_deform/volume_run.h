// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_DEFORM_VOLUME_RUN_H
#define ARAP_DEFORM_VOLUME_RUN_H

// What the two volume paths of the tool share (run_volume.cpp: the surface's inside, meshed by TetGen
// or Mesh_3; run_wrap.cpp: its alpha wrap): the named parameters from the options, the selection split
// as the through-volume functions take it, TetGen's output kept off standard output. Two translation
// units, not one: each instantiates the volume front for every tet-* energy (the meshers are
// meshers.cpp's), and together they were the slowest unit of the build.

#include "front_run.h"
#include "input.h"
#include "options.h"
#include "progress.h"
#include "report.h"

#include <ARAP/parameters.h>

#include <CGAL/property_map.h>

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <utility>
#include <vector>

#include <fcntl.h>
#include <unistd.h>

namespace arap_tool {

// TetGen's library prints with printf on standard output, which the tool keeps for --help: while it
// runs, file descriptor 1 goes to standard error (to /dev/null with --quiet).
class Stdout_to_stderr
{
public:
  explicit Stdout_to_stderr(bool discard)
  {
    std::cout.flush();
    std::fflush(stdout);
    m_saved = ::dup(STDOUT_FILENO);
    const int target = discard ? ::open("/dev/null", O_WRONLY | O_CLOEXEC) : ::dup(STDERR_FILENO);
    if(m_saved >= 0 && target >= 0)
      ::dup2(target, STDOUT_FILENO);
    if(target >= 0)
      ::close(target);
  }
  ~Stdout_to_stderr()
  {
    std::fflush(stdout);
    if(m_saved >= 0)
    {
      ::dup2(m_saved, STDOUT_FILENO);
      ::close(m_saved);
    }
  }
  Stdout_to_stderr(const Stdout_to_stderr&) = delete;
  Stdout_to_stderr& operator=(const Stdout_to_stderr&) = delete;

private:
  int m_saved = -1;
};

// The named parameters of every volume path but the mesher's, from the options.
inline auto deformation_parameters(const Options& o, Progress_display& progress)
{
  return ARAP::parameters::record_energy(
    !o.stats.empty(),
    ARAP::parameters::progress(
      ARAP::Progress_callback(progress.callback()),
      ARAP::parameters::threads(
        o.threads,
        ARAP::parameters::sr_alpha(
          o.alpha,
          ARAP::parameters::smooth_rotation_update(
            o.sr_update,
            ARAP::parameters::acceleration(
              o.accelerate,
              ARAP::parameters::negative_weights(
                o.negative_weights,
                ARAP::parameters::converge_to(
                  o.converge_to,
                  ARAP::parameters::tolerance(o.tolerance,
                                              CGAL::parameters::number_of_iterations(o.iterations))))))))));
}

// The named parameters of the volume paths: TetGen's switches too when TetGen is there.
inline auto volume_parameters(const Options& o, Progress_display& progress)
{
#if defined(ARAP_TETGEN_ENABLED)
  return ARAP::parameters::tetgen_switches(o.tetgen, deformation_parameters(o, progress));
#else
  return deformation_parameters(o, progress);
#endif
}

// The handle energies of the selection (--soft-handles: every handle soft, --point-handles: points of
// faces, which are points of the solid) added to `np`, and `f` called with the result, with
// --rigidity's weights per surface vertex (the library carries them to the solid's cells) or without
// them (nothing scaled). Empty soft weights and points are the plain run.
template <class NamedParameters, class F>
void with_handle_parameters(const Options& o, const Surface_input& in, std::size_t controls, const NamedParameters& np,
                            const F& f)
{
  const auto handles = ARAP::parameters::point_handles(
    in.point_handles,
    ARAP::parameters::soft_controls(o.soft_handles > 0 ? std::vector<double>(controls, o.soft_handles) : std::vector<double>(),
                                    np));
  if(in.rigidity.empty())
    f(handles);
  else
    f(ARAP::parameters::cell_weight_map(CGAL::make_property_map(in.rigidity), handles));
}

// The selection as the through-volume functions take it: the ROI vertices, the controls and their
// targets, by vertex index, in the vertex and point types of the mesh they are given.
template <class VertexIndex, class TargetPoint>
void split_selection(const Surface_input& in, std::vector<VertexIndex>& roi, std::vector<VertexIndex>& controls,
                     std::vector<TargetPoint>& targets)
{
  for(std::size_t i = 0; i < in.status.size(); ++i)
  {
    const VertexIndex v(static_cast<typename VertexIndex::size_type>(i));
    if(in.status[i] == ARAP::IO::Selection_status::roi)
      roi.push_back(v);
    else if(in.status[i] == ARAP::IO::Selection_status::control)
    {
      controls.push_back(v);
      const Point t = in.target(i);
      targets.push_back(TargetPoint(t.x(), t.y(), t.z()));
    }
  }
}

// What a through-volume report (ARAP::Through_volume_report, ARAP::Through_wrap_report) says of the
// deformation, as the surface paths' Deformation_result says it, the weights reported; the meshing's
// figures are the caller's. `report`'s run is moved out.
template <class Report>
Deformation_result result_of(const Options& o, Report& report)
{
  Deformation_result result;
  result.run = std::move(report.run);
  result.preprocess_seconds = report.preprocess_seconds;
  // The report's deformation time includes the preprocessing (the solid's factorization).
  result.deform_seconds = (std::max)(0.0, report.deform_seconds - report.preprocess_seconds);
  result.factorization = report.factorization;
  result.weights = report.weights;
  report_weights(o, result);
  return result;
}

// The tet-* energy of --energy through the surface's alpha wrap (run_wrap.cpp), for run_volume(): the
// mesh is changed only on success. \throws Tool_error.
Deformation_result deform_through_wrap(const Options& o, Surface_input& in);

} // namespace arap_tool

#endif // ARAP_DEFORM_VOLUME_RUN_H
