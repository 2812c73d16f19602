// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

// arap_studio_client URL [--script FILE]: drives a studio session from a script (doc/studio.md, The
// headless client). Each line is a JSON message to send or a directive; every message received is
// printed on standard output, one line each.

#include "client.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <iostream>
#include <set>
#include <sstream>
#include <thread>

using namespace arap_studio;
using nlohmann::json;

namespace {

void print(const Received& r)
{
  if(!r.binary)
  {
    std::cout << r.data << '\n';
    return;
  }
  const Frame& f = *r.frame;
  std::size_t values = 0;
  for(const Run& run : f.runs)
    values += run.count;
  std::cout << json{{"binary", f.kind}, {"update", f.update}, {"n", f.n}, {"runs", f.runs.size()}, {"values", values}}.dump()
            << '\n';
}

double percentile(std::vector<double> v, double p)
{
  if(v.empty())
    return std::nan("");
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, std::size_t(p * double(v.size() - 1) + 0.5))];
}

// Receives until `done`, printing everything.
json until(Studio_client& c, const std::function<bool(const Received&)>& done, std::chrono::milliseconds timeout)
{
  return c
    .wait_for(
      [&](const Received& r) {
        print(r);
        return done(r);
      },
      timeout)
    .json;
}

// Prints what arrives within `ms` milliseconds.
void drain(Studio_client& c, long ms)
{
  const auto end = std::chrono::steady_clock::now() + std::chrono::milliseconds(ms);
  while(std::chrono::steady_clock::now() < end)
  {
    try
    {
      print(c.receive(std::chrono::duration_cast<std::chrono::milliseconds>(end - std::chrono::steady_clock::now()) +
                      std::chrono::milliseconds(1)));
    }
    catch(const Client_error&)
    {
      return;
    }
  }
}

} // namespace

int main(int argc, char** argv)
{
  if(argc < 2 || std::string(argv[1]) == "--help")
  {
    std::cout << "usage: arap_studio_client URL [--script FILE]\n"
                 "Lines: a JSON message to send, or: wait converged | wait TYPE | positions FILE | sleep MS |\n"
                 "drag GROUP DX DY DZ FRAMES MS | bench FILE | time JSON (doc/studio.md, The headless client)\n";
    return argc < 2 ? 2 : 0;
  }
  std::ifstream script_file;
  std::istream* script = &std::cin;
  if(argc == 4 && std::string(argv[2]) == "--script")
  {
    script_file.open(argv[3]);
    if(!script_file)
    {
      std::cerr << "arap_studio_client: cannot open " << argv[3] << std::endl;
      return 2;
    }
    script = &script_file;
  }
  try
  {
    Studio_client client(parse_address(argv[1]));
    const auto long_wait = std::chrono::minutes(10);
    // The drag's record, for bench.
    std::vector<double> server_ms, gaps, latencies;
    double drag_seconds = 0, settle_ms = 0;
    std::size_t drag_updates = 0, drag_edits = 0;
    for(std::string line; std::getline(*script, line);)
    {
      if(line.empty() || line[0] == '#')
        continue;
      std::istringstream words(line);
      std::string word;
      words >> word;
      if(word == "wait")
      {
        std::string what;
        words >> what;
        if(what == "converged")
          until(client, [](const Received& r) {
            const std::string phase = r.binary ? "" : r.json.value("phase", "");
            return !r.binary && r.json.value("type", "") == "status" &&
                   (phase == "converged" || phase == "failed" || (phase == "stopped" && r.json.value("total_rounds", 0) > 0));
          }, long_wait);
        else
          until(client, [&](const Received& r) { return !r.binary && r.json.value("type", "") == what; }, long_wait);
      }
      else if(word == "positions")
      {
        std::string file;
        words >> file;
        const std::vector<double> xyz = client.positions(long_wait);
        std::ofstream out(file);
        out.precision(17);
        for(std::size_t i = 0; i < xyz.size(); i += 3)
          out << xyz[i] << ' ' << xyz[i + 1] << ' ' << xyz[i + 2] << '\n';
      }
      else if(word == "sleep")
      {
        long ms = 0;
        words >> ms;
        drain(client, ms);
      }
      else if(word == "drag")
      {
        int group = 0, frames = 1;
        double d[3] = {0, 0, 0}, ms = 16;
        words >> group >> d[0] >> d[1] >> d[2] >> frames >> ms;
        const std::size_t first_status = client.statuses().size();
        const auto start = std::chrono::steady_clock::now();
        std::vector<std::chrono::steady_clock::time_point> sent;
        for(int k = 1; k <= frames; ++k)
        {
          sent.push_back(std::chrono::steady_clock::now());
          const double s = double(k) / frames;
          json m = json::array({1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, s * d[0], s * d[1], s * d[2], 1});
          client.send(json{{"type", "transform"}, {"group", group}, {"matrix", m}, {"end", k == frames}});
          const auto next = start + std::chrono::microseconds(long(1000 * ms * k));
          while(std::chrono::steady_clock::now() < next)
          {
            try
            {
              print(client.receive(std::chrono::duration_cast<std::chrono::milliseconds>(next - std::chrono::steady_clock::now()) +
                                   std::chrono::milliseconds(1)));
            }
            catch(const Client_error&)
            {
              break;
            }
          }
        }
        const auto end = std::chrono::steady_clock::now();
        drag_seconds = std::chrono::duration<double>(end - start).count();
        until(client, [](const Received& r) {
          return !r.binary && r.json.value("type", "") == "status" && r.json.value("phase", "") != "deforming";
        }, long_wait);
        settle_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - end).count();
        server_ms.clear();
        gaps.clear();
        drag_updates = 0;
        std::set<std::uint64_t> edits; // the changes the updates took: an update per answered input
        auto& st = client.statuses();
        for(std::size_t k = first_status; k < st.size(); ++k)
          if(st[k].at <= end && st[k].status.value("rounds", 0) > 0)
          {
            ++drag_updates;
            edits.insert(st[k].status.value("edit", std::uint64_t(0)));
            server_ms.push_back(st[k].status.value("server_ms", 0.0));
            if(k > first_status)
              gaps.push_back(std::chrono::duration<double, std::milli>(st[k].at - st[k - 1].at).count());
          }
        drag_edits = edits.size();
        // From each move to the first update that took it: each accepted move is one edit of the
        // session, so the last move's (the release's) edit is the newest one the statuses report,
        // the settle's included, and move k's is frames - k before it.
        latencies.clear();
        std::uint64_t last = 0;
        for(std::size_t k = first_status; k < st.size(); ++k)
          last = std::max(last, st[k].status.value("edit", std::uint64_t(0)));
        if(last > 0)
        {
          for(int k = 1; k <= frames; ++k)
          {
            if(last < std::uint64_t(frames - k))
              continue;
            const std::uint64_t edit = last - std::uint64_t(frames - k);
            for(std::size_t j = first_status; j < st.size(); ++j)
              if(st[j].status.value("rounds", 0) > 0 && st[j].status.value("edit", std::uint64_t(0)) >= edit &&
                 st[j].at >= sent[std::size_t(k - 1)])
              {
                latencies.push_back(std::chrono::duration<double, std::milli>(st[j].at - sent[std::size_t(k - 1)]).count());
                break;
              }
          }
        }
      }
      else if(word == "bench")
      {
        std::string file;
        words >> file;
        const json j{{"drag_seconds", drag_seconds},
                     {"updates", drag_updates},
                     {"inputs_answered", drag_edits},
                     {"inputs_answered_per_second", drag_seconds > 0 ? double(drag_edits) / drag_seconds : 0},
                     {"updates_per_second", drag_seconds > 0 ? double(drag_updates) / drag_seconds : 0},
                     {"server_ms_median", percentile(server_ms, 0.5)},
                     {"server_ms_p95", percentile(server_ms, 0.95)},
                     {"gap_ms_median", percentile(gaps, 0.5)},
                     {"gap_ms_p95", percentile(gaps, 0.95)},
                     {"input_to_update_ms_median", percentile(latencies, 0.5)},
                     {"input_to_update_ms_p95", percentile(latencies, 0.95)},
                     {"settle_ms", settle_ms}};
        std::ofstream(file) << j.dump(2) << '\n';
      }
      else if(word == "time")
      {
        // Sends the rest of the line and reports the time to the next update with positions.
        const std::string text = line.substr(line.find(' ') + 1);
        const auto start = std::chrono::steady_clock::now();
        client.send_text(text);
        until(client, [](const Received& r) {
          return !r.binary && r.json.value("type", "") == "status" && r.json.value("rounds", 0) > 0;
        }, long_wait);
        std::cout << json{{"time_ms", std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count()}}
                       .dump()
                  << '\n';
      }
      else
      {
        client.send_text(line);
        drain(client, 0);
      }
      std::cout.flush();
    }
    drain(client, 200);
    return 0;
  }
  catch(const std::exception& e)
  {
    std::cerr << "arap_studio_client: error: " << e.what() << std::endl;
    return 1;
  }
}
