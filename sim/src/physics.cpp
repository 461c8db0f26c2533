#include "physics.hpp"

#include <box2d/box2d.h>

#include <algorithm>
#include <cmath>

#include "trackcover/sim/resources.hpp"

namespace trackcover::sim {

namespace {
// Body user data: vehicle index + 1; 0 marks the wall.
int VehicleOf(b2Fixture* fixture) {
  return static_cast<int>(fixture->GetBody()->GetUserData().pointer) - 1;
}
// Requests that differ from Box2D's float result by less than this are float rounding.
constexpr double kDisplacementTolerance = 1e-3;  // m
}  // namespace

// Collects contact starts (events) and which bodies the solver touched (to sync out).
class ContactRecorder : public b2ContactListener {
 public:
  explicit ContactRecorder(int n) : touched(n, 0) {}
  void BeginContact(b2Contact* contact) override {
    const int a = VehicleOf(contact->GetFixtureA());
    const int b = VehicleOf(contact->GetFixtureB());
    if (a < 0 && b < 0) return;
    if (a < 0) {
      begun.push_back({b, ContactEvent::kWall});
    } else if (b < 0) {
      begun.push_back({a, ContactEvent::kWall});
    } else {
      begun.push_back({std::min(a, b), std::max(a, b)});
    }
  }
  void PreSolve(b2Contact* contact, const b2Manifold* /*old_manifold*/) override {
    const int a = VehicleOf(contact->GetFixtureA());
    const int b = VehicleOf(contact->GetFixtureB());
    if (a >= 0) touched[a] = 1;
    if (b >= 0) touched[b] = 1;
  }
  std::vector<std::pair<int, int>> begun;
  std::vector<char> touched;
};

PhysicsWorld::PhysicsWorld(const Region& region, std::span<const double> hull_radii,
                           std::span<const Eigen::Vector2d> initial_positions)
    : world_(std::make_unique<b2World>(b2Vec2(0.0f, 0.0f))),
      recorder_(std::make_unique<ContactRecorder>(static_cast<int>(hull_radii.size()))),
      min_hull_radius_(
          hull_radii.empty() ? 1.0 : *std::min_element(hull_radii.begin(), hull_radii.end())) {
  world_->SetContactListener(recorder_.get());
  world_->SetAllowSleeping(false);

  // The region's boundary: four two-sided edges on one static body.
  b2BodyDef wall_def;
  wall_def.userData.pointer = 0;
  b2Body* wall = world_->CreateBody(&wall_def);
  const b2Vec2 corners[4] = {{static_cast<float>(region.x_min), static_cast<float>(region.y_min)},
                             {static_cast<float>(region.x_max), static_cast<float>(region.y_min)},
                             {static_cast<float>(region.x_max), static_cast<float>(region.y_max)},
                             {static_cast<float>(region.x_min), static_cast<float>(region.y_max)}};
  for (int e = 0; e < 4; ++e) {
    b2EdgeShape edge;
    edge.SetTwoSided(corners[e], corners[(e + 1) % 4]);
    wall->CreateFixture(&edge, 0.0f);
  }

  bodies_.reserve(hull_radii.size());
  for (std::size_t i = 0; i < hull_radii.size(); ++i) {
    b2BodyDef def;
    def.type = b2_dynamicBody;
    def.position.Set(static_cast<float>(initial_positions[i].x()),
                     static_cast<float>(initial_positions[i].y()));
    def.fixedRotation = true;
    // Continuous collision between vehicles: without it two hulls closing at 2 m per step
    // overlap by up to that much before the first manifold exists.
    def.bullet = true;
    def.userData.pointer = static_cast<uintptr_t>(i + 1);
    b2Body* body = world_->CreateBody(&def);
    b2CircleShape circle;
    circle.m_radius = static_cast<float>(hull_radii[i]);
    b2FixtureDef fixture;
    fixture.shape = &circle;
    fixture.density = 1.0f;
    fixture.friction = 0.0f;
    fixture.restitution = 0.0f;
    body->CreateFixture(&fixture);
    bodies_.push_back(body);
  }
}

PhysicsWorld::~PhysicsWorld() = default;

int PhysicsWorld::SubSteps(double max_translation, double min_hull_radius) {
  const double per_substep = std::min(2.0 * min_hull_radius, 1.0);
  // The loader refuses a vehicle whose top speed needs more (limits::kMaxSubStepsPerStep); the
  // clamp keeps the count an int should a step still ask for more (or for infinity).
  const double substeps =
      std::min(std::ceil(max_translation / per_substep - 1e-9), limits::kMaxSubStepsPerStep);
  return std::max(1, static_cast<int>(substeps));
}

void PhysicsWorld::Advance(std::span<const Eigen::Vector2d> from, std::span<Eigen::Vector2d> to,
                           double dt, int step, double time, StepEvents& events) {
  const std::size_t n = bodies_.size();
  double max_translation = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    b2Body* body = bodies_[i];
    const b2Vec2 p = body->GetPosition();
    // Re-sync only bodies whose Box2D position drifted from ours: SetTransform re-inserts the
    // body into the broad phase, which would double the cost of a step if done for all.
    if (std::abs(p.x - from[i].x()) > kDisplacementTolerance ||
        std::abs(p.y - from[i].y()) > kDisplacementTolerance) {
      body->SetTransform(b2Vec2(static_cast<float>(from[i].x()), static_cast<float>(from[i].y())),
                         0.0f);
    }
    const Eigen::Vector2d v = (to[i] - from[i]) / dt;
    body->SetLinearVelocity(b2Vec2(static_cast<float>(v.x()), static_cast<float>(v.y())));
    max_translation = std::max(max_translation, (to[i] - from[i]).norm());
  }

  std::fill(recorder_->touched.begin(), recorder_->touched.end(), 0);
  recorder_->begun.clear();
  const int substeps = SubSteps(max_translation, min_hull_radius_);
  const float h = static_cast<float>(dt / substeps);
  for (int s = 0; s < substeps; ++s) {
    if (s > 0) {
      // The solver changes velocities on contact; untouched bodies keep their request.
      for (std::size_t i = 0; i < n; ++i) {
        if (!recorder_->touched[i]) continue;
        const Eigen::Vector2d v = (to[i] - from[i]) / dt;
        bodies_[i]->SetLinearVelocity(b2Vec2(static_cast<float>(v.x()), static_cast<float>(v.y())));
      }
    }
    world_->Step(h, 8, 3);
  }

  for (std::size_t i = 0; i < n; ++i) {
    const b2Vec2 p = bodies_[i]->GetPosition();
    if (std::abs(p.x - to[i].x()) > kDisplacementTolerance ||
        std::abs(p.y - to[i].y()) > kDisplacementTolerance) {
      to[i] = Eigen::Vector2d(p.x, p.y);
      events.displaced_vehicles.push_back(static_cast<int>(i));
    }
  }
  std::sort(recorder_->begun.begin(), recorder_->begun.end());
  recorder_->begun.erase(std::unique(recorder_->begun.begin(), recorder_->begun.end()),
                         recorder_->begun.end());
  for (const auto& [a, b] : recorder_->begun) {
    events.contacts.push_back(ContactEvent{step, time, a, b});
  }
}

}  // namespace trackcover::sim
