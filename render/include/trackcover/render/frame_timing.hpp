#pragma once
// Which world step each video frame shows.
#include <vector>

namespace trackcover::render {

// A video at `fps` over (t0, tf] has frames f = 1..N, N = floor((tf - t0) fps), frame f at
// t = t0 + f / fps showing world step k = round((t - t0) / dt), clamped to [0, K].
std::vector<int> FrameSteps(double t0, double tf, double dt, double fps);

// The steps nearest to fractions q of the horizon (the figure's instants), clamped to [0, K].
int StepAtFraction(double t0, double tf, double dt, double fraction);

}  // namespace trackcover::render
