// render_probe: starts a backend in a fresh process and reports it, so tests can
// break the environment (variables) without touching their own process.
//   render_probe BACKEND                -> backend=, renderer=, version=, fallback=
//   render_probe BACKEND --hash W H     -> also hash= of richFrame() at W x H
// Exit 0 on success, 2 when the backend does not start (message on stderr).
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>

#include <gamecam/render/backend.h>
#include <gamecam/render/llvmpipe_tuning.h>
#include <gamecam/render/renderer.h>

#include "test_scenes.h"

int main(int argc, char** argv) {
  using namespace gamecam::render;
  if (argc < 2) {
    std::cerr << "usage: render_probe BACKEND [--hash W H]\n";
    return 2;
  }
  tuneMallocForLlvmpipe();
  try {
    std::unique_ptr<Backend> backend;
    int w = 64, h = 36;
    const bool hash = argc == 5 && std::string(argv[2]) == "--hash";
    if (hash) {
      w = std::atoi(argv[3]);
      h = std::atoi(argv[4]);
    }
    backend = createBackend(argv[1], w, h);
    std::cout << "backend=" << backend->name() << "\nrenderer=" << backend->glRenderer()
              << "\nversion=" << backend->glVersion() << "\nfallback=" << backend->fallbackReason()
              << "\n";
    if (hash) {
      Renderer renderer(*backend);
      renderer.upload(testing::richScene());
      Image image;
      renderer.render(testing::richFrame(w, h), image);
      char hex[32];
      std::snprintf(hex, sizeof hex, "%016llx",
                    static_cast<unsigned long long>(testing::imageHash(image)));
      std::cout << "hash=" << hex << "\n";
    }
  } catch (const BackendError& e) {
    std::cerr << "render_probe: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
