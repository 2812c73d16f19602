// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_DEFORM_CHECK_PLY_OBJ_H
#define ARAP_DEFORM_CHECK_PLY_OBJ_H

// What CGAL's PLY and OBJ readers (CGAL 5.5) misbehave on, read before them: the PLY header (element
// counts checked against the file's size before CGAL reserves memory for them, the property layouts
// its reader crashes on: test/fuzz/regressions) and the OBJ f lines it silently misreads (a reference
// "3.5" read as 3, index 0, relative indices resolved against the final vertex count). A v line with
// a bad coordinate CGAL refuses with "error while reading OBJ vertex." and no line: the check here
// names the line. An index past the vertices would be caught by the soup check too, but in CGAL's
// 0-based numbering. No CGAL.

#include "check_off.h"

#include <algorithm>
#include <cstddef>
#include <istream>
#include <sstream>
#include <string>
#include <vector>

namespace arap_tool {

/// What a reading of a PLY header found (`Off_check::Result`): `unchecked` for a well-formed header,
/// whose elements CGAL's reader then reads; `malformed` with the line and the problem otherwise.
typedef Off_check Ply_check;

/// Reads the header of a PLY file (up to `end_header`) and reports what CGAL's PLY reader would
/// misbehave on: a missing `ply` magic or `format` line, a `property` before any `element` (CGAL then
/// reads past an empty vector), an unknown property type, an element count that is not a whole
/// number or that the rest of the file is too short to hold (CGAL would first reserve that much
/// memory), and a missing vertex element with x, y, z or face element with a vertex-index list.
inline Ply_check check_ply_header(std::istream& in)
{
  Ply_check check;
  auto malformed = [&check](std::size_t line, const std::string& what) { return check.malformed_at(line, what); };
  auto scalar_size = [](const std::string& type) -> std::size_t {
    static const char* const one[] = {"char", "uchar", "int8", "uint8"};
    static const char* const two[] = {"short", "ushort", "int16", "uint16"};
    static const char* const four[] = {"int", "uint", "float", "int32", "uint32", "float32"};
    static const char* const eight[] = {"double", "float64"};
    for(const char* t : one)
      if(type == t)
        return 1;
    for(const char* t : two)
      if(type == t)
        return 2;
    for(const char* t : four)
      if(type == t)
        return 4;
    for(const char* t : eight)
      if(type == t)
        return 8;
    return 0;
  };
  struct Element
  {
    std::string name;
    std::size_t count = 0;
    std::size_t min_bytes = 0; // of one element in a binary file
    std::vector<std::string> properties;
    std::vector<std::string> types; // of the properties; a list's is its value type
    bool has_index_list = false;
  };
  std::vector<Element> elements;
  std::string line, format;
  std::size_t number = 0;
  bool ended = false;
  while(std::getline(in, line))
  {
    ++number;
    if(!line.empty() && line.back() == '\r')
      line.pop_back();
    std::istringstream words(line);
    std::vector<std::string> w;
    for(std::string t; words >> t;)
      w.push_back(t);
    if(number == 1)
    {
      if(w.size() != 1 || w[0] != "ply")
        return malformed(number, "a PLY file starts with a line 'ply'");
      continue;
    }
    if(w.empty() || w[0] == "comment" || w[0] == "obj_info")
      continue;
    if(w[0] == "end_header")
    {
      ended = true;
      break;
    }
    if(w[0] == "format")
    {
      if(!format.empty() || w.size() != 3 || w[2] != "1.0" ||
         (w[1] != "ascii" && w[1] != "binary_little_endian" && w[1] != "binary_big_endian"))
        return malformed(number, "expected one 'format ascii|binary_little_endian|binary_big_endian 1.0' line");
      format = w[1];
    }
    else if(w[0] == "element")
    {
      Element e;
      if(w.size() != 3 || !internal::parse_count(w[2], e.count))
        return malformed(number, "expected 'element NAME COUNT' with a whole number COUNT");
      e.name = w[1];
      elements.push_back(e);
    }
    else if(w[0] == "property")
    {
      if(elements.empty())
        return malformed(number, "a property before any element");
      Element& e = elements.back();
      if(w.size() == 5 && w[1] == "list")
      {
        if(!scalar_size(w[2]) || !scalar_size(w[3]) || w[2] == "float" || w[2] == "double" || w[2] == "float32" ||
           w[2] == "float64")
          return malformed(number, "expected 'property list COUNT_TYPE VALUE_TYPE NAME' with an integer COUNT_TYPE");
        e.min_bytes += scalar_size(w[2]);
        e.properties.push_back(w[4]);
        e.types.push_back(w[3]);
        if(w[4] == "vertex_indices" || w[4] == "vertex_index")
        {
          // CGAL reads 32-bit indices only; a list of another type would be skipped without a word.
          if(w[3] != "int" && w[3] != "uint" && w[3] != "int32" && w[3] != "uint32")
            return malformed(number, "the face indices are '" + w[3] + "'; use int or uint (32-bit) indices");
          e.has_index_list = true;
        }
      }
      else if(w.size() == 3 && scalar_size(w[1]))
      {
        e.min_bytes += scalar_size(w[1]);
        e.properties.push_back(w[2]);
        e.types.push_back(w[1]);
      }
      else
        return malformed(number, "expected 'property TYPE NAME' or 'property list COUNT_TYPE VALUE_TYPE NAME' "
                                 "with a PLY type (char, uchar, short, ushort, int, uint, float, double, ...)");
    }
    else
      return malformed(number, "unknown header line '" + line.substr(0, 40) + "'");
  }
  if(in.bad())
    return malformed(0, "read error");
  if(!ended)
    return malformed(number, "the header has no 'end_header' line");
  if(format.empty())
    return malformed(number, "the header has no 'format' line");

  const std::streampos body = in.tellg();
  in.seekg(0, std::ios::end);
  const std::streamoff remaining = body < 0 ? 0 : std::streamoff(in.tellg() - body);
  bool has_vertices = false;
  long double needed = 0; // bytes the elements need at the least
  for(const Element& e : elements)
  {
    // Binary: each element at least its fixed part; ASCII: each element at least one character and
    // one separator per property.
    const std::size_t per = format == "ascii" ? 2 * std::max<std::size_t>(e.properties.size(), 1) : e.min_bytes;
    needed += static_cast<long double>(e.count) * static_cast<long double>(per);
    if(e.name == "vertex")
    {
      for(const char* axis : {"x", "y", "z"})
      {
        const auto at = std::find(e.properties.begin(), e.properties.end(), axis);
        if(at == e.properties.end())
          return malformed(0, "the vertex element has no x, y and z properties");
        // CGAL's reader dereferences a null pointer for coordinates of another type.
        const std::string& type = e.types[std::size_t(at - e.properties.begin())];
        if(type != "float" && type != "double" && type != "float32" && type != "float64")
          return malformed(0, std::string("the vertex coordinate ") + axis + " is '" + type +
                                "'; CGAL reads float or double coordinates only");
      }
      has_vertices = true;
    }
    if(e.name == "face" && !e.has_index_list)
      return malformed(0, "the face element has no 'vertex_indices' list property");
  }
  if(!has_vertices)
    return malformed(0, "the header declares no vertex element");
  // One separator short is fine in ASCII (the last number may end the file).
  if(needed > static_cast<long double>(remaining) + 1)
    return malformed(0, "the header declares more elements than the file holds (the file is truncated, or a count "
                        "is wrong)");
  check.result = Ply_check::unchecked;
  return check;
}

/// What a strict reading of an OBJ file found (`Off_check::Result`; `unchecked` is not used).
typedef Off_check Obj_check;

/// Reads the `v` and `f` lines of an OBJ file, reporting what CGAL's OBJ reader silently truncates or
/// misreads: coordinates that are not finite numbers, vertex indices that are not integers, are 0 or
/// out of range, and negative (relative) indices before the last vertex, which CGAL resolves against
/// the total vertex count instead of the vertices read so far. Other lines are left to CGAL.
inline Obj_check check_obj(std::istream& in)
{
  Obj_check check;
  auto malformed = [&check](std::size_t line, const std::string& what) { return check.malformed_at(line, what); };
  std::string line;
  std::size_t number = 0, vertices = 0, faces = 0;
  std::size_t relative_line = 0, vertices_at_relative = 0;
  while(std::getline(in, line))
  {
    ++number;
    std::istringstream words(line);
    std::string keyword;
    if(!(words >> keyword))
      continue;
    if(keyword == "v")
    {
      std::vector<std::string> tokens;
      for(std::string w; words >> w && w[0] != '#';)
        tokens.push_back(w);
      if(tokens.size() < 3)
        return malformed(number, "vertex " + std::to_string(vertices) + " has " + std::to_string(tokens.size()) +
                                   " coordinates instead of 3");
      for(std::size_t k = 0; k < 3; ++k)
      {
        double x;
        if(!internal::parse_finite_double(tokens[k], x))
          return malformed(number, "coordinate '" + tokens[k].substr(0, 32) + "' of vertex " +
                                     std::to_string(vertices) + " is not a finite number");
      }
      ++vertices;
    }
    else if(keyword == "f")
    {
      for(std::string w; words >> w && w[0] != '#';)
      {
        const std::string index_text = w.substr(0, w.find('/'));
        const bool negative = !index_text.empty() && index_text[0] == '-';
        std::size_t index = 0;
        if(!internal::parse_count(negative ? index_text.substr(1) : index_text, index))
          return malformed(number, "face " + std::to_string(faces) + ": vertex reference '" + w.substr(0, 32) +
                                     "' does not start with an integer index");
        if(index == 0)
          return malformed(number, "face " + std::to_string(faces) + ": vertex index 0 is invalid (OBJ counts from 1)");
        if(index > vertices)
          return malformed(number, "face " + std::to_string(faces) + ": vertex index " + (negative ? "-" : "") +
                                     std::to_string(index) + " refers to a vertex not defined before it (" +
                                     std::to_string(vertices) + " so far)");
        if(negative && relative_line == 0)
        {
          relative_line = number;
          vertices_at_relative = vertices;
        }
      }
      ++faces;
    }
  }
  if(in.bad())
    return check.malformed_at(0, "read error");
  // A file without a vertex or a face is left to the check of the soup after CGAL's reading.
  if(relative_line != 0 && vertices_at_relative != vertices)
    return malformed(relative_line, "relative (negative) vertex indices followed by more vertices are not supported; "
                                    "use absolute indices");
  check.result = Obj_check::well_formed;
  check.vertices = vertices;
  check.faces = faces;
  return check;
}


} // namespace arap_tool

#endif // ARAP_DEFORM_CHECK_PLY_OBJ_H
