#pragma once
// Box2D adapter: sync vehicle positions in, step, sync the contact-resolved positions out.
#include <Eigen/Core>
#include <memory>
#include <span>
#include <vector>

#include "trackcover/sim/events.hpp"
#include "trackcover/sim/scenario.hpp"

class b2World;
class b2Body;

namespace trackcover::sim {

class ContactRecorder;

class PhysicsWorld {
 public:
  PhysicsWorld(const Region& region, std::span<const double> hull_radii,
               std::span<const Eigen::Vector2d> initial_positions);
  ~PhysicsWorld();

  // Moves every hull from `from` towards `to` over dt. Where Box2D's contact solution differs
  // from the request, `to` is overwritten and the vehicle listed as displaced; bodies that
  // touched nothing keep the exact double-precision request.
  void Advance(std::span<const Eigen::Vector2d> from, std::span<Eigen::Vector2d> to, double dt,
               int step, double time, StepEvents& events);

  // Box2D steps per world step: a sub-step moves a hull at most its diameter and 1 m, under
  // Box2D's 2 m per-step translation cap; continuous collision handles the rest.
  static int SubSteps(double max_translation, double min_hull_radius);

 private:
  std::unique_ptr<b2World> world_;
  std::unique_ptr<ContactRecorder> recorder_;
  std::vector<b2Body*> bodies_;
  double min_hull_radius_;
};

}  // namespace trackcover::sim
