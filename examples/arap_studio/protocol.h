// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_STUDIO_PROTOCOL_H
#define ARAP_STUDIO_PROTOCOL_H

// The messages of doc/studio.md: the client's JSON requests decoded and checked for their types,
// ranges and sizes (what does not depend on the session; the session checks ids and groups), and
// the server's JSON replies and binary frames encoded. No CGAL, no Beast: the unit tests and the
// fuzz target use it as it is.

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace arap_studio {

// The limits doc/studio.md states.
constexpr std::size_t max_message_bytes = 96u << 20;
constexpr std::size_t max_upload_bytes = 64u << 20;
constexpr std::size_t max_groups = 64;
constexpr std::size_t max_undo = 100;
constexpr int max_json_depth = 8;

// A request refused: what to reply (`error` with the request's type and id when they were read).
struct Protocol_error
{
  std::string message;
  std::string request;         // the type, if it was read
  std::optional<std::int64_t> id;
};

enum class Request_type
{
  hello,
  select,
  select_all_roi,
  clear_selection,
  new_group,
  delete_group,
  transform,
  settings,
  reset,
  overwrite_initial_geometry,
  undo,
  redo,
  load_selection,
  load_transform,
  load_mesh,
  save,
  get_positions,
  overlay
};

const char* name_of(Request_type t);

// The names `settings` accepts: the library's tables of weights and accelerations
// (Solver/Option_names.h), and the meshers of arap_deform's --mesher.
const std::vector<std::string>& weights_names();
const std::vector<std::string>& acceleration_names();
const std::vector<std::string>& mesher_names();

// What `settings` may change; absent fields stay as they are.
struct Settings_change
{
  std::optional<std::string> energy, weights, acceleration, mesher;
  std::optional<double> alpha, frame_budget_ms, converge_to, tolerance;
  std::optional<unsigned> iterations;
};

struct Request
{
  Request_type type = Request_type::hello;
  std::optional<std::int64_t> id;
  std::string mode;                // select: roi, control, erase
  std::vector<std::uint32_t> vertices;
  std::optional<std::int64_t> group;
  std::optional<std::int64_t> stroke;
  std::array<double, 16> matrix{}; // transform: column-major
  bool end = false;
  Settings_change settings;
  std::string text;                // load_selection: .sel, load_transform: .def
  std::string name;                // load_mesh
  std::string data, ele;           // load_mesh: the decoded bytes
  std::string what, format;        // save
  std::string precision = "f64";   // get_positions
  bool rigidity = false;           // overlay: the per-vertex rigidity errors with every update
};

// Decodes and checks one text frame. `max_vertices` bounds the id arrays before the session checks
// each id. \throws Protocol_error.
Request decode_request(const std::string& text, std::size_t max_vertices);

// Strict base64 (RFC 4648, with padding; no whitespace). \return nullopt if `text` is not base64.
std::optional<std::string> decode_base64(const std::string& text);
std::string encode_base64(const std::string& bytes);

// A 4x4 matrix, column-major as three.js has it, applied to a point.
std::array<double, 3> transform_point(const std::array<double, 16>& m, const std::array<double, 3>& p);
std::array<double, 16> identity_matrix();

// The reply `error`.
std::string encode_error(const Protocol_error& e);

// Binary frames (doc/studio.md, Binary frames).
enum Frame_kind : std::uint32_t
{
  frame_positions_f32 = 1,
  frame_positions_f64 = 2,
  frame_triangles = 4,
  frame_selection = 5,
  frame_rigidity = 6, // one f32 per vertex: the rigidity error of the deformed mesh there
  frame_face_sizes = 7 // one u32 per face of a polygon mesh: its corners, its fan's triangles + 2
};

struct Run
{
  std::uint32_t first = 0;
  std::uint32_t count = 0;
};

// The runs of consecutive indices i in [0, n) for which `keep(i)` holds.
template <class Keep>
std::vector<Run> runs_where(std::size_t n, const Keep& keep)
{
  std::vector<Run> runs;
  for(std::size_t i = 0; i < n;)
  {
    if(!keep(i))
    {
      ++i;
      continue;
    }
    std::size_t j = i;
    while(j < n && keep(j))
      ++j;
    runs.push_back({std::uint32_t(i), std::uint32_t(j - i)});
    i = j;
  }
  return runs;
}

// A positions frame of `runs` of `xyz` (3 doubles per vertex, `n` vertices), as f32 or f64.
std::string encode_positions(std::uint32_t kind, std::uint32_t update, const std::vector<double>& xyz,
                             const std::vector<Run>& runs);
// A selection frame of `runs` of `codes`.
std::string encode_selection(const std::vector<std::uint32_t>& codes, const std::vector<Run>& runs);
// The triangles frame: one run of every triangle.
std::string encode_triangles(const std::vector<std::uint32_t>& triangle_ids);
// The rigidity frame of update `update`: one run of every vertex's error, as f32.
std::string encode_rigidity(std::uint32_t update, const std::vector<double>& errors);
// The face sizes frame: one run of every face.
std::string encode_face_sizes(const std::vector<std::uint32_t>& sizes);

// A frame decoded (the client, the tests): its header, and the values of each run widened to
// double (positions) or kept as integers (triangles, codes).
struct Frame
{
  std::uint32_t kind = 0, update = 0, n = 0;
  std::vector<Run> runs;
  std::vector<double> reals;          // positions: 3 per vertex of each run, in run order; rigidity: 1
  std::vector<std::uint32_t> integers; // triangles (3 per triangle), codes (1 per vertex), face sizes
};
// \throws Protocol_error if the bytes are no well-formed frame (short, counts beyond n, overlapping
// the end).
Frame decode_frame(const std::string& bytes);

} // namespace arap_studio

#endif // ARAP_STUDIO_PROTOCOL_H
