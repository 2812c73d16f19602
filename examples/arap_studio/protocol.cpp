// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

// Decoding and checking the client's JSON messages, encoding the server's (doc/studio.md; the
// binary frames: frames.cpp). nlohmann-json
// parses; every field is read through one checked accessor per type, so that a wrong type, a
// non-integer id or an out-of-range number is one clear error and never an exception of the library.

#include "protocol.h"

#include <ARAP/Energies/Edge_weights.h>
#include <ARAP/Solver/Option_names.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <limits>
#include <utility>

namespace arap_studio {

namespace {

using nlohmann::json;

// The names of a library option table (Solver/Option_names.h), as the tool spells them.
template <class Enum>
std::vector<std::string> names_of(const ARAP::Option_names<Enum>& table)
{
  std::vector<std::string> names;
  for(const auto& entry : table)
    names.push_back(entry.first);
  return names;
}

const std::pair<const char*, Request_type> request_names[] = {
  {"hello", Request_type::hello},
  {"select", Request_type::select},
  {"select_all_roi", Request_type::select_all_roi},
  {"clear_selection", Request_type::clear_selection},
  {"new_group", Request_type::new_group},
  {"delete_group", Request_type::delete_group},
  {"transform", Request_type::transform},
  {"settings", Request_type::settings},
  {"reset", Request_type::reset},
  {"overwrite_initial_geometry", Request_type::overwrite_initial_geometry},
  {"undo", Request_type::undo},
  {"redo", Request_type::redo},
  {"load_selection", Request_type::load_selection},
  {"load_transform", Request_type::load_transform},
  {"load_mesh", Request_type::load_mesh},
  {"save", Request_type::save},
  {"get_positions", Request_type::get_positions},
  {"overlay", Request_type::overlay}};

// The largest integer a double (hence JavaScript) holds exactly.
constexpr double max_exact_integer = 9007199254740992.0;

// Nesting is checked before nlohmann parses, on the raw text: a message of a million '[' is refused
// in one pass instead of building a million nested values.
bool nesting_within(const std::string& text, int limit)
{
  int depth = 0;
  bool in_string = false;
  for(std::size_t i = 0; i < text.size(); ++i)
  {
    const char c = text[i];
    if(in_string)
    {
      if(c == '\\')
        ++i;
      else if(c == '"')
        in_string = false;
      continue;
    }
    if(c == '"')
      in_string = true;
    else if(c == '[' || c == '{')
    {
      if(++depth > limit)
        return false;
    }
    else if(c == ']' || c == '}')
      --depth;
  }
  return true;
}

std::string integer_range(double low, double high)
{
  return "[" + std::to_string(std::int64_t(low)) + ", " + std::to_string(std::int64_t(high)) + "]";
}

class Fields
{
public:
  Fields(const json& object, Protocol_error& context) : m_object(object), m_context(context) {}

  [[noreturn]] void fail(const std::string& message) const
  {
    Protocol_error e = m_context;
    e.message = message;
    throw e;
  }

  const json* find(const char* name) const
  {
    const auto it = m_object.find(name);
    return it == m_object.end() ? nullptr : &*it;
  }

  double number(const char* name, double low, double high) const
  {
    const json* v = find(name);
    if(!v)
      fail(std::string("missing field '") + name + "'");
    return number_value(*v, name, low, high);
  }

  std::optional<double> optional_number(const char* name, double low, double high) const
  {
    const json* v = find(name);
    if(!v)
      return std::nullopt;
    return number_value(*v, name, low, high);
  }

  double number_value(const json& v, const std::string& name, double low, double high) const
  {
    if(!v.is_number())
      fail("'" + name + "' must be a number, not " + v.type_name());
    const double x = v.get<double>();
    if(!std::isfinite(x))
      fail("'" + name + "' must be finite");
    if(!(x >= low && x <= high))
      fail("'" + name + "' is " + json(x).dump() + "; it must be in [" + json(low).dump() + ", " + json(high).dump() + "]");
    return x;
  }

  std::int64_t integer_value(const json& v, const std::string& name, double low, double high) const
  {
    if(!v.is_number())
      fail("'" + name + "' must be an integer, not " + v.type_name());
    if(v.is_number_integer())
    {
      // Unsigned values beyond int64 are refused by the range check on their double value.
      const double x = v.is_number_unsigned() ? double(v.get<std::uint64_t>()) : double(v.get<std::int64_t>());
      if(!(x >= low && x <= high))
        fail("'" + name + "' is " + v.dump() + "; it must be an integer in " + integer_range(low, high));
      return v.is_number_unsigned() ? std::int64_t(v.get<std::uint64_t>()) : v.get<std::int64_t>();
    }
    const double x = v.get<double>();
    if(!std::isfinite(x) || std::floor(x) != x)
      fail("'" + name + "' must be an integer");
    if(!(x >= low && x <= high))
      fail("'" + name + "' is " + json(x).dump() + "; it must be an integer in " + integer_range(low, high));
    return std::int64_t(x);
  }

  std::optional<std::int64_t> optional_integer(const char* name, double low, double high) const
  {
    const json* v = find(name);
    if(!v)
      return std::nullopt;
    return integer_value(*v, name, low, high);
  }

  std::int64_t integer(const char* name, double low, double high) const
  {
    const json* v = find(name);
    if(!v)
      fail(std::string("missing field '") + name + "'");
    return integer_value(*v, name, low, high);
  }

  std::optional<std::string> optional_string(const char* name, std::size_t max_size) const
  {
    const json* v = find(name);
    if(!v)
      return std::nullopt;
    if(!v->is_string())
      fail(std::string("'") + name + "' must be a string, not " + v->type_name());
    const std::string& s = v->get_ref<const std::string&>();
    if(s.size() > max_size)
      fail(std::string("'") + name + "' has " + std::to_string(s.size()) + " bytes; at most " +
           std::to_string(max_size) + " are accepted");
    return s;
  }

  std::string string(const char* name, std::size_t max_size) const
  {
    std::optional<std::string> s = optional_string(name, max_size);
    if(!s)
      fail(std::string("missing field '") + name + "'");
    return *s;
  }

  // A string among `choices`.
  std::optional<std::string> optional_choice(const char* name, const std::vector<std::string>& choices) const
  {
    std::optional<std::string> s = optional_string(name, 64);
    if(!s)
      return s;
    std::string listed;
    for(const std::string& c : choices)
    {
      if(*s == c)
        return s;
      listed += (listed.empty() ? "" : ", ") + c;
    }
    fail(std::string("'") + name + "' is \"" + *s + "\"; it must be one of " + listed);
  }

  bool boolean(const char* name) const
  {
    if(!find(name))
      fail(std::string("missing field '") + name + "' (true or false)");
    return optional_bool(name, false);
  }

  bool optional_bool(const char* name, bool otherwise) const
  {
    const json* v = find(name);
    if(!v)
      return otherwise;
    if(!v->is_boolean())
      fail(std::string("'") + name + "' must be true or false, not " + v->type_name());
    return v->get<bool>();
  }

private:
  const json& m_object;
  Protocol_error& m_context;
};

} // namespace

const std::vector<std::string>& weights_names()
{
  static const std::vector<std::string> names = names_of(ARAP::edge_weights_names());
  return names;
}

const std::vector<std::string>& acceleration_names()
{
  static const std::vector<std::string> names = names_of(ARAP::acceleration_names());
  return names;
}

const std::vector<std::string>& mesher_names()
{
  static const std::vector<std::string> names = {"tetgen", "cgal"};
  return names;
}

const char* name_of(Request_type t)
{
  for(const auto& [name, type] : request_names)
    if(type == t)
      return name;
  return "unknown";
}

Request decode_request(const std::string& text, std::size_t max_vertices)
{
  Protocol_error context;
  if(text.size() > max_message_bytes)
    throw Protocol_error{"the message has " + std::to_string(text.size()) + " bytes; at most " +
                           std::to_string(max_message_bytes) + " are accepted",
                         "", std::nullopt};
  if(!nesting_within(text, max_json_depth))
    throw Protocol_error{"the message nests deeper than " + std::to_string(max_json_depth) + " levels", "", std::nullopt};
  // No exceptions from the parser: a malformed text is a discarded value.
  const json message = json::parse(text, nullptr, false);
  if(message.is_discarded())
    throw Protocol_error{"the message is not valid JSON", "", std::nullopt};
  if(!message.is_object())
    throw Protocol_error{std::string("the message must be a JSON object, not ") + message.type_name(), "", std::nullopt};

  Fields f(message, context);
  if(const json* id = f.find("id"))
    context.id = f.integer_value(*id, "id", 0, max_exact_integer - 1);
  const json* type = f.find("type");
  if(!type)
    f.fail("missing field 'type'");
  if(!type->is_string())
    f.fail(std::string("'type' must be a string, not ") + type->type_name());
  const std::string& type_name = type->get_ref<const std::string&>();
  Request r;
  bool known = false;
  for(const auto& [name, t] : request_names)
    if(type_name == name)
    {
      r.type = t;
      known = true;
    }
  if(!known)
    f.fail("unknown message type \"" + type_name.substr(0, 64) + "\"");
  context.request = type_name;
  r.id = context.id;

  const double max_group = double(max_groups);
  switch(r.type)
  {
    case Request_type::select:
    {
      const std::optional<std::string> mode = f.optional_choice("mode", {"roi", "control", "erase"});
      if(!mode)
        f.fail("missing field 'mode' (roi, control or erase)");
      r.mode = *mode;
      const json* vertices = f.find("vertices");
      if(!vertices)
        f.fail("missing field 'vertices'");
      if(!vertices->is_array())
        f.fail(std::string("'vertices' must be an array of vertex ids, not ") + vertices->type_name());
      if(vertices->size() > max_vertices)
        f.fail("'vertices' has " + std::to_string(vertices->size()) + " ids; the mesh has " +
               std::to_string(max_vertices) + " vertices");
      r.vertices.reserve(vertices->size());
      for(const json& v : *vertices)
        r.vertices.push_back(std::uint32_t(f.integer_value(v, "vertices[]", 0, 4294967295.0)));
      if(r.mode == "control")
        r.group = f.integer("group", 0, max_group - 1);
      r.stroke = f.optional_integer("stroke", 0, max_exact_integer - 1);
      break;
    }
    case Request_type::delete_group:
      r.group = f.integer("group", 0, max_group - 1);
      break;
    case Request_type::transform:
    {
      r.group = f.integer("group", 0, max_group - 1);
      const json* m = f.find("matrix");
      if(!m)
        f.fail("missing field 'matrix'");
      if(!m->is_array() || m->size() != 16)
        f.fail("'matrix' must be an array of 16 numbers (column-major, as three.js Matrix4.elements)");
      for(std::size_t k = 0; k < 16; ++k)
        r.matrix[k] = f.number_value((*m)[k], "matrix[" + std::to_string(k) + "]", -1e300, 1e300);
      // Row 4 of a column-major matrix: elements 3, 7, 11, 15.
      if(std::abs(r.matrix[3]) > 1e-9 || std::abs(r.matrix[7]) > 1e-9 || std::abs(r.matrix[11]) > 1e-9 ||
         std::abs(r.matrix[15] - 1) > 1e-9)
        f.fail("'matrix' is not affine: its last row must be (0, 0, 0, 1)");
      r.end = f.optional_bool("end", false);
      break;
    }
    case Request_type::settings:
    {
      Settings_change& s = r.settings;
      s.energy = f.optional_string("energy", 64);
      s.weights = f.optional_choice("weights", weights_names());
      s.acceleration = f.optional_choice("acceleration", acceleration_names());
      s.mesher = f.optional_choice("mesher", mesher_names());
      s.alpha = f.optional_number("alpha", 0, 1e6);
      s.frame_budget_ms = f.optional_number("frame_budget_ms", 1, 1000);
      s.converge_to = f.optional_number("converge_to", 0, 1);
      s.tolerance = f.optional_number("tolerance", 0, 1);
      if(const std::optional<std::int64_t> k = f.optional_integer("iterations", 1, 1e6))
        s.iterations = unsigned(*k);
      break;
    }
    case Request_type::load_selection:
      r.text = f.string("sel", max_upload_bytes);
      break;
    case Request_type::load_transform:
      r.text = f.string("def", max_upload_bytes);
      r.group = f.optional_integer("group", 0, max_group - 1).value_or(0);
      break;
    case Request_type::load_mesh:
    {
      r.name = f.string("name", 255);
      const std::size_t base64_max = (max_upload_bytes + 2) / 3 * 4;
      const std::optional<std::string> data = decode_base64(f.string("data", base64_max));
      if(!data)
        f.fail("'data' is not base64");
      r.data = *data;
      if(const std::optional<std::string> ele = f.optional_string("ele", base64_max))
      {
        const std::optional<std::string> bytes = decode_base64(*ele);
        if(!bytes)
          f.fail("'ele' is not base64");
        r.ele = *bytes;
      }
      if(r.data.size() + r.ele.size() > max_upload_bytes)
        f.fail("the upload has " + std::to_string(r.data.size() + r.ele.size()) + " bytes; at most " +
               std::to_string(max_upload_bytes) + " are accepted");
      break;
    }
    case Request_type::save:
    {
      const std::optional<std::string> what = f.optional_choice("what", {"mesh", "selection", "session"});
      if(!what)
        f.fail("missing field 'what' (mesh, selection or session)");
      r.what = *what;
      r.format = f.optional_choice("format", {"off", "obj", "ply", "mesh", "vtk", "vtu"}).value_or("off");
      break;
    }
    case Request_type::get_positions:
      r.precision = f.optional_choice("precision", {"f64", "f32"}).value_or("f64");
      break;
    case Request_type::overlay:
      r.rigidity = f.boolean("rigidity");
      break;
    default:
      break;
  }
  return r;
}

std::optional<std::string> decode_base64(const std::string& text)
{
  // Beast's base64 is in its detail namespace and stops silently at a bad character: a strict
  // decoder is a few lines.
  auto value = [](char c) -> int {
    if(c >= 'A' && c <= 'Z')
      return c - 'A';
    if(c >= 'a' && c <= 'z')
      return c - 'a' + 26;
    if(c >= '0' && c <= '9')
      return c - '0' + 52;
    if(c == '+')
      return 62;
    if(c == '/')
      return 63;
    return -1;
  };
  if(text.size() % 4 != 0)
    return std::nullopt;
  std::string out;
  out.reserve(text.size() / 4 * 3);
  for(std::size_t i = 0; i < text.size(); i += 4)
  {
    const bool last = i + 4 == text.size();
    int v[4];
    int padding = 0;
    for(int k = 0; k < 4; ++k)
    {
      const char c = text[i + std::size_t(k)];
      if(c == '=' && last && k >= 2)
      {
        v[k] = 0;
        ++padding;
        continue;
      }
      if(padding > 0)
        return std::nullopt; // a character after '='
      v[k] = value(c);
      if(v[k] < 0)
        return std::nullopt;
    }
    const unsigned bits = unsigned(v[0]) << 18 | unsigned(v[1]) << 12 | unsigned(v[2]) << 6 | unsigned(v[3]);
    out.push_back(char((bits >> 16) & 0xff));
    if(padding < 2)
      out.push_back(char((bits >> 8) & 0xff));
    if(padding < 1)
      out.push_back(char(bits & 0xff));
  }
  return out;
}

std::string encode_base64(const std::string& bytes)
{
  static const char digits[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for(std::size_t i = 0; i < bytes.size(); i += 3)
  {
    const std::size_t left = bytes.size() - i;
    unsigned bits = unsigned(static_cast<unsigned char>(bytes[i])) << 16;
    if(left > 1)
      bits |= unsigned(static_cast<unsigned char>(bytes[i + 1])) << 8;
    if(left > 2)
      bits |= unsigned(static_cast<unsigned char>(bytes[i + 2]));
    out.push_back(digits[(bits >> 18) & 63]);
    out.push_back(digits[(bits >> 12) & 63]);
    out.push_back(left > 1 ? digits[(bits >> 6) & 63] : '=');
    out.push_back(left > 2 ? digits[bits & 63] : '=');
  }
  return out;
}

std::array<double, 3> transform_point(const std::array<double, 16>& m, const std::array<double, 3>& p)
{
  return {m[0] * p[0] + m[4] * p[1] + m[8] * p[2] + m[12], m[1] * p[0] + m[5] * p[1] + m[9] * p[2] + m[13],
          m[2] * p[0] + m[6] * p[1] + m[10] * p[2] + m[14]};
}

std::array<double, 16> identity_matrix()
{
  return {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
}

std::string encode_error(const Protocol_error& e)
{
  json j;
  j["type"] = "error";
  j["id"] = e.id ? json(*e.id) : json(nullptr);
  j["request"] = e.request.empty() ? json(nullptr) : json(e.request);
  j["message"] = e.message;
  return j.dump(-1, ' ', false, json::error_handler_t::replace);
}

} // namespace arap_studio
