// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

// arap_studio: a local server that deforms a mesh on the ARAP library while a page (three.js) paints
// the selection and drags the controls. The protocol and the security rules: doc/studio.md.

#include "options.h"
#include "server.h"
#include "static_files.h"
#include "studio.h"
#include "worker.h"

#include "atomic_output.h"

#include <boost/asio/io_context.hpp>
#include <boost/asio/post.hpp>
#include <boost/asio/signal_set.hpp>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#ifndef ARAP_DATA_DIR
#define ARAP_DATA_DIR "data"
#endif
#ifndef ARAP_STUDIO_WEB_DIR
#define ARAP_STUDIO_WEB_DIR "examples/arap_studio/web"
#endif

namespace {

namespace fs = std::filesystem;
using namespace arap_studio;

std::string read_text(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  if(!in)
    throw Studio_error("cannot open " + path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

bool loopback(const std::string& host)
{
  return host == "127.0.0.1" || host == "localhost" || host == "::1" || host.compare(0, 4, "127.") == 0;
}

} // namespace

int main(int argc, char** argv)
{
  Studio_options o;
  if(const std::optional<int> code = parse_studio_options(argc, argv, o))
    return *code;
  auto note = [&](const std::string& s) {
    if(!o.quiet)
      std::cerr << "arap_studio: " << s << std::endl;
  };
  try
  {
    if(o.mesh.empty())
      o.mesh = std::string(ARAP_DATA_DIR) + "/botsch08/cactus.off";
    if(o.web_dir.empty())
      o.web_dir = ARAP_STUDIO_WEB_DIR;
    std::shared_ptr<const Loaded_mesh> mesh;
    try
    {
      mesh = std::make_shared<const Loaded_mesh>(load_mesh(o.mesh, o.mesh));
    }
    catch(const Studio_error& e)
    {
      std::cerr << "arap_studio: error: " << e.what() << std::endl;
      return 3;
    }
    std::error_code ec;
    fs::create_directories(o.out_dir, ec);
    if(ec)
      throw Studio_error("cannot make --out-dir " + o.out_dir + ": " + ec.message());
    Studio_config config{fs::canonical(o.out_dir).string(), fs::temp_directory_path().string()};
    const Static_files files(o.web_dir);

    boost::asio::io_context io(1);
    Studio* studio_on_io = nullptr;
    Worker worker(
      [&io, &studio_on_io](Publication p) {
        boost::asio::post(io, [&studio_on_io, p = std::move(p)]() mutable {
          if(studio_on_io)
            studio_on_io->on_publication(std::move(p));
        });
      },
      true);
    Studio studio(config, mesh, worker);
    studio_on_io = &studio;
    worker.post_load(mesh, std::nullopt);
    if(!o.energy.empty())
      studio.set_energy(o.energy);
    try
    {
      if(!o.selection.empty())
        studio.load_selection_text(read_text(o.selection), o.selection);
      if(!o.transform.empty())
        studio.load_transform_text(read_text(o.transform), 0, o.transform);
    }
    catch(const Studio_error& e)
    {
      std::cerr << "arap_studio: error: " << e.what() << std::endl;
      return 3;
    }
    if(!loopback(o.host))
      std::cerr << "arap_studio: warning: listening on " << o.host
                << ", beyond this machine: anyone who learns the token can drive the studio and write into "
                << config.out_dir << std::endl;
    const std::string token = random_token();
    Server server(io, studio, files, o.host, static_cast<unsigned short>(o.port), token);
    const std::string shown = o.host.find(':') != std::string::npos ? "[" + o.host + "]" : o.host;
    std::cout << "http://" << shown << ":" << server.port() << "/?token=" << token << std::endl;
    note(mesh->name + ": " + std::to_string(mesh->vertices()) + " vertices, " +
         std::to_string(mesh->triangles.size() / 3) + " triangles; page from " + o.web_dir + " (" +
         std::to_string(files.size()) + " files); saved files go to " + config.out_dir);
    // arap_deform's atomic output installs its own SIGINT/SIGTERM handlers (remove the temporary, then
    // die by the signal) on its first write, which would replace the signal set's after the first
    // save. Installed now, before the signal set, they never are again: the signal set stops the
    // server, and the outputs' destructors remove their temporaries.
    arap_tool::internal::install_cleanup_handlers();
    boost::asio::signal_set signals(io, SIGINT, SIGTERM);
    signals.async_wait([&io](const boost::system::error_code&, int) { io.stop(); });
    io.run();
    return 0;
  }
  catch(const Studio_error& e)
  {
    std::cerr << "arap_studio: error: " << e.what() << std::endl;
    return 1;
  }
  catch(const std::exception& e)
  {
    std::cerr << "arap_studio: error: internal error: " << e.what() << std::endl;
    return 1;
  }
}
