#pragma once
// Mesa allocates and frees per draw and glibc then trims the heap back each time: page faults
// were ~20% of a frame. Raising the trim threshold and top pad doubles the frame rate
// (64 -> 145 fps at 1280x720). Process-wide, so the executable calls it once at start-up of a
// rendering command rather than the library doing it behind its back.
namespace trackcover::render {

void TuneAllocatorForRendering();

}  // namespace trackcover::render
