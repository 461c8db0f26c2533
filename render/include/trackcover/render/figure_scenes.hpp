#pragma once
// The paper's still figures, as scenes: Fig. 4/5 (trajectories, FoVs and the pdf at several
// instants, one panel each, side by side) and Fig. 6 (one sensor's control histories with the
// +-1 bounds).
#include <Eigen/Core>
#include <string>
#include <vector>

#include "trackcover/render/frame_state.hpp"
#include "trackcover/render/map_style.hpp"
#include "trackcover/render/scene.hpp"

namespace trackcover::render {

// One panel per state, left to right; a shared title, legend and (if any state has a density)
// a colour scale relative to each panel's own maximum.
Scene BuildTrajectoriesFigure(const std::vector<FrameState>& panels, const std::string& title,
                              int width, int height, const MapStyle& style = {});

// A height at which `panels` side-by-side panels of `region` fill `width` with little spare.
int SuggestedTrajectoriesHeight(int width, int panels, const sim::Region& region);

struct ControlHistory {
  int sensor = 0;
  std::vector<double> times;       // step edges t_0 .. t_K
  std::vector<Eigen::Vector2d> u;  // u[k] held over [t_k, t_{k+1}) (zero-order hold)
};

ControlHistory ControlHistoryOf(const sim::MissionRecord& record, int sensor);

// u_x over time above u_y over time, each with dashed lines at -1 and +1.
Scene BuildControlsFigure(const ControlHistory& history, const std::string& title, int width,
                          int height, const MapStyle& style = {});

// Plot rectangles of the two panels (u_x first), for tests.
std::vector<Mapping> ControlsFigureMappings(const ControlHistory& history, int width, int height);

}  // namespace trackcover::render
