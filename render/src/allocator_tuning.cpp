#include "trackcover/render/allocator_tuning.hpp"

#include <malloc.h>

namespace trackcover::render {

void TuneAllocatorForRendering() {
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  mallopt(M_TOP_PAD, 64 << 20);
}

}  // namespace trackcover::render
