// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

// The binary frames of the protocol (doc/studio.md, "Binary frames"): positions, selection codes,
// triangles, rigidity errors and face sizes, encoded by the server and decoded, with every length checked, by the client and the
// tests.
#include "protocol.h"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <optional>
#include <string>
#include <vector>

namespace arap_studio {

namespace {

void put_u32(std::string& out, std::uint32_t v)
{
  const char bytes[4] = {char(v & 0xff), char((v >> 8) & 0xff), char((v >> 16) & 0xff), char((v >> 24) & 0xff)};
  out.append(bytes, 4);
}

void put_f32(std::string& out, double x)
{
  const float v = float(x);
  char bytes[4];
  std::memcpy(bytes, &v, 4);
  out.append(bytes, 4);
}

std::uint32_t get_u32(const std::string& in, std::size_t at)
{
  const auto b = [&](std::size_t k) { return std::uint32_t(static_cast<unsigned char>(in[at + k])); };
  return b(0) | b(1) << 8 | b(2) << 16 | b(3) << 24;
}

// The machine is little-endian (x86, ARM as Linux runs them): values are copied as they are.
static_assert(sizeof(float) == 4 && sizeof(double) == 8, "IEEE single and double");

std::string header(std::uint32_t kind, std::uint32_t update, std::uint32_t n, std::size_t runs, std::size_t bytes)
{
  std::string out;
  out.reserve(16 + 8 * runs + bytes);
  put_u32(out, kind);
  put_u32(out, update);
  put_u32(out, n);
  put_u32(out, std::uint32_t(runs));
  return out;
}

} // namespace

std::string encode_positions(std::uint32_t kind, std::uint32_t update, const std::vector<double>& xyz,
                             const std::vector<Run>& runs)
{
  const std::size_t width = kind == frame_positions_f64 ? 8 : 4;
  std::size_t values = 0;
  for(const Run& r : runs)
    values += r.count;
  std::string out = header(kind, update, std::uint32_t(xyz.size() / 3), runs.size(), values * 3 * width);
  for(const Run& r : runs)
  {
    put_u32(out, r.first);
    put_u32(out, r.count);
    const double* p = xyz.data() + 3 * std::size_t(r.first);
    if(kind == frame_positions_f64)
      out.append(reinterpret_cast<const char*>(p), 3 * std::size_t(r.count) * 8);
    else
    {
      // Converted in place rather than appended value by value: a live frame of a large mesh holds
      // millions of values, encoded on the I/O thread while the next moves wait to be read.
      const std::size_t at = out.size(), values = 3 * std::size_t(r.count);
      out.resize(at + 4 * values);
      char* dst = &out[at];
      for(std::size_t k = 0; k < values; ++k)
      {
        const float v = float(p[k]);
        std::memcpy(dst + 4 * k, &v, 4);
      }
    }
  }
  return out;
}

std::string encode_selection(const std::vector<std::uint32_t>& codes, const std::vector<Run>& runs)
{
  std::size_t values = 0;
  for(const Run& r : runs)
    values += r.count;
  std::string out = header(frame_selection, 0, std::uint32_t(codes.size()), runs.size(), values * 4);
  for(const Run& r : runs)
  {
    put_u32(out, r.first);
    put_u32(out, r.count);
    for(std::size_t k = 0; k < r.count; ++k)
      put_u32(out, codes[r.first + k]);
  }
  return out;
}

// A frame of one run of every item, `per` integers each.
static std::string encode_integers(std::uint32_t kind, const std::vector<std::uint32_t>& values, std::size_t per)
{
  const std::uint32_t n = std::uint32_t(values.size() / per);
  std::string out = header(kind, 0, n, 1, values.size() * 4);
  put_u32(out, 0);
  put_u32(out, n);
  for(std::uint32_t v : values)
    put_u32(out, v);
  return out;
}

std::string encode_triangles(const std::vector<std::uint32_t>& triangle_ids)
{
  return encode_integers(frame_triangles, triangle_ids, 3);
}

std::string encode_face_sizes(const std::vector<std::uint32_t>& sizes)
{
  return encode_integers(frame_face_sizes, sizes, 1);
}

std::string encode_rigidity(std::uint32_t update, const std::vector<double>& errors)
{
  const std::uint32_t n = std::uint32_t(errors.size());
  std::string out = header(frame_rigidity, update, n, 1, errors.size() * 4);
  put_u32(out, 0);
  put_u32(out, n);
  for(double e : errors)
    put_f32(out, e);
  return out;
}

Frame decode_frame(const std::string& bytes)
{
  auto bad = [](const std::string& why) { return Protocol_error{"malformed binary frame: " + why, "", std::nullopt}; };
  if(bytes.size() < 16)
    throw bad("shorter than its 16-byte header");
  Frame f;
  f.kind = get_u32(bytes, 0);
  f.update = get_u32(bytes, 4);
  f.n = get_u32(bytes, 8);
  const std::uint32_t runs = get_u32(bytes, 12);
  std::size_t width = 0, per = 0;
  switch(f.kind)
  {
    case frame_positions_f32: width = 4; per = 3; break;
    case frame_positions_f64: width = 8; per = 3; break;
    case frame_triangles: width = 4; per = 3; break;
    case frame_selection: width = 4; per = 1; break;
    case frame_rigidity: width = 4; per = 1; break;
    case frame_face_sizes: width = 4; per = 1; break;
    default: throw bad("unknown kind " + std::to_string(f.kind));
  }
  std::size_t at = 16;
  for(std::uint32_t k = 0; k < runs; ++k)
  {
    if(bytes.size() - at < 8)
      throw bad("run " + std::to_string(k) + " is cut off");
    const Run r{get_u32(bytes, at), get_u32(bytes, at + 4)};
    at += 8;
    if(std::uint64_t(r.first) + r.count > f.n)
      throw bad("run " + std::to_string(k) + " goes beyond the count " + std::to_string(f.n));
    const std::size_t size = std::size_t(r.count) * per * width;
    if(bytes.size() - at < size)
      throw bad("the values of run " + std::to_string(k) + " are cut off");
    // Reserved per run (its length is checked above), at least doubling, so that a frame of thousands
    // of runs does not copy its values over and over: the client, standing in for a page in the
    // benchmarks, must not fall behind on a large mesh's frames.
    auto make_room = [&](auto& values) {
      const std::size_t needed = values.size() + std::size_t(r.count) * per;
      if(needed > values.capacity())
        values.reserve(std::max(needed, 2 * values.capacity()));
    };
    if(f.kind == frame_positions_f64 || f.kind == frame_positions_f32 || f.kind == frame_rigidity)
      make_room(f.reals);
    else
      make_room(f.integers);
    for(std::size_t v = 0; v < std::size_t(r.count) * per; ++v, at += width)
    {
      if(f.kind == frame_positions_f64)
      {
        double x;
        std::memcpy(&x, bytes.data() + at, 8);
        f.reals.push_back(x);
      }
      else if(f.kind == frame_positions_f32 || f.kind == frame_rigidity)
      {
        float x;
        std::memcpy(&x, bytes.data() + at, 4);
        f.reals.push_back(double(x));
      }
      else
        f.integers.push_back(get_u32(bytes, at));
    }
    f.runs.push_back(r);
  }
  if(at != bytes.size())
    throw bad(std::to_string(bytes.size() - at) + " bytes after the last run");
  return f;
}

} // namespace arap_studio
