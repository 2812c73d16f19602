// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

// The studio's message handler (examples/arap_studio/studio.h) with its deformation, in process and
// without a network: the input is messages, one per line, given to Studio::handle() on a 6x6 grid
// as a page would send them; after each, the deformation takes one turn (Worker::run_once()) and the
// page's queue is drained (every frame encoded and decoded again). Whatever the messages (malformed
// JSON, wrong types, huge counts, out-of-range ids, non-finite numbers, any order), what must hold:
// no crash, every reply valid JSON or a well-formed frame, every position finite, every rigidity
// error finite and >= 0, and nothing written outside the output folder.

#include "studio.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

using namespace arap_studio;

namespace {

namespace fs = std::filesystem;

// The grid and the folders, made once per process.
struct Fixture
{
  fs::path folder;
  std::shared_ptr<const Loaded_mesh> mesh;

  Fixture()
  {
    folder = fs::temp_directory_path() / ("arap_fuzz_studio_" + std::to_string(::getpid()));
    fs::create_directories(folder / "out");
    fs::create_directories(folder / "uploads");
    std::ofstream off(folder / "grid.off");
    const int k = 6;
    off << "OFF\n" << k * k << ' ' << 2 * (k - 1) * (k - 1) << " 0\n";
    for(int j = 0; j < k; ++j)
      for(int i = 0; i < k; ++i)
        off << i << ' ' << j << ' ' << 0.1 * ((i * 7 + j * 3) % 5) << '\n';
    for(int j = 0; j + 1 < k; ++j)
      for(int i = 0; i + 1 < k; ++i)
      {
        const int a = j * k + i;
        off << "3 " << a << ' ' << a + 1 << ' ' << a + k + 1 << "\n3 " << a << ' ' << a + k + 1 << ' ' << a + k << '\n';
      }
    off.close();
    mesh = std::make_shared<const Loaded_mesh>(load_mesh((folder / "grid.off").string(), "grid.off"));
  }
};

void check(const Outgoing& o)
{
  if(o.binary)
  {
    const Frame f = decode_frame(o.data); // throws (and so aborts the run) on a malformed frame
    for(double x : f.reals)
      if(!std::isfinite(x) || (f.kind == frame_rigidity && !(x >= 0)))
        std::abort();
    return;
  }
  if(nlohmann::json::parse(o.data, nullptr, false).is_discarded())
    std::abort();
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  static Fixture fixture;
  Studio* studio = nullptr;
  Worker worker(
    [&studio](Publication p) {
      if(studio)
        studio->on_publication(std::move(p));
    },
    false);
  Studio s(Studio_config{(fixture.folder / "out").string(), (fixture.folder / "uploads").string()}, fixture.mesh, worker);
  studio = &s;
  worker.post_load(fixture.mesh, std::nullopt);
  worker.run_once();
  auto page = std::make_shared<Page>();
  s.add_page(page);
  const std::string input(reinterpret_cast<const char*>(data), size);
  std::size_t at = 0;
  while(at <= input.size())
  {
    std::size_t end = input.find('\n', at);
    if(end == std::string::npos)
      end = input.size();
    s.handle(*page, input.substr(at, end - at));
    for(int turn = 0; turn < 3 && worker.run_once(); ++turn)
    {
    }
    while(std::optional<Outgoing> o = s.next_message(*page))
      check(*o);
    at = end + 1;
  }
  // Saved files only in the output folder, and no upload left behind.
  for(const fs::directory_entry& e : fs::directory_iterator(fixture.folder))
    if(e.path().filename() != "out" && e.path().filename() != "uploads" && e.path().filename() != "grid.off")
      std::abort();
  if(!fs::is_empty(fixture.folder / "uploads"))
    std::abort();
  return 0;
}
