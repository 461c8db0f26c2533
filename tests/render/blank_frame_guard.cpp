// Built on purpose with libGL linked before libOSMesa: on Debian 12 the gl* calls then go to
// glvnd's context-less dispatch and every frame comes back blank, with no GL error. The
// renderer must refuse to start rather than write blank videos. Exit 0 when it refused.
#include <cstdio>
#include <string>

#include "trackcover/render/offscreen_renderer.hpp"

int main() {
  try {
    trackcover::render::OffscreenRenderer renderer(64, 48);
    std::puts("FAIL: the renderer started although its GL calls cannot reach OSMesa");
    return 1;
  } catch (const trackcover::render::MissingDependencyError& e) {
    const std::string message = e.what();
    if (message.find("blank frame") == std::string::npos) {
      std::printf("FAIL: unexpected error: %s\n", e.what());
      return 1;
    }
    std::printf("ok: %s\n", e.what());
    return 0;
  }
}
