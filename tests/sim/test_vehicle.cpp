#include <catch2/catch.hpp>
#include <cmath>

#include "trackcover/sim/vehicle.hpp"

using namespace trackcover::sim;

TEST_CASE("single integrator ZOH is s + b dt u", "[vehicle]") {
  const DiscreteDynamics d = Discretize(VehicleDynamics::SingleIntegrator(10.0), 0.1);
  CHECK((d.ad - Eigen::MatrixXd::Identity(2, 2)).norm() < 1e-15);
  CHECK((d.bd - Eigen::MatrixXd::Identity(2, 2) * 1.0).norm() < 1e-14);
}

TEST_CASE("double integrator ZOH matches the analytic solution", "[vehicle]") {
  const double a = 3.0, dt = 0.25;
  SECTION("undamped") {
    const DiscreteDynamics d = Discretize(VehicleDynamics::DoubleIntegrator(a, 0.0), dt);
    Eigen::VectorXd s(4);
    s << 1.0, -2.0, 0.5, 4.0;
    const Eigen::Vector2d u(0.3, -1.0);
    const Eigen::VectorXd next = d.ad * s + d.bd * u;
    for (int c = 0; c < 2; ++c) {
      CHECK(next[c] == Approx(s[c] + s[2 + c] * dt + 0.5 * a * u[c] * dt * dt).epsilon(1e-13));
      CHECK(next[2 + c] == Approx(s[2 + c] + a * u[c] * dt).epsilon(1e-13));
    }
  }
  SECTION("damped") {
    const double c = 0.8;
    const DiscreteDynamics d = Discretize(VehicleDynamics::DoubleIntegrator(a, c), dt);
    Eigen::VectorXd s(4);
    s << 1.0, -2.0, 0.5, 4.0;
    const Eigen::Vector2d u(0.3, -1.0);
    const Eigen::VectorXd next = d.ad * s + d.bd * u;
    const double e = std::exp(-c * dt);
    for (int k = 0; k < 2; ++k) {
      const double v = s[2 + k], f = a * u[k];
      CHECK(next[2 + k] == Approx(v * e + f * (1 - e) / c).epsilon(1e-12));
      CHECK(next[k] ==
            Approx(s[k] + v * (1 - e) / c + f * (dt / c - (1 - e) / (c * c))).epsilon(1e-12));
    }
  }
}

TEST_CASE("general LTI ZOH agrees with fine RK4 integration", "[vehicle]") {
  Eigen::MatrixXd a(3, 3), b(3, 2);
  a << -0.5, 1.0, 0.2, -1.0, -0.3, 0.0, 0.4, 0.1, -0.9;
  b << 0.0, 1.0, 2.0, 0.0, 0.5, -0.5;
  const double dt = 0.4;
  const DiscreteDynamics d = Discretize(VehicleDynamics::General(a, b), dt);
  Eigen::VectorXd s(3);
  s << 1.0, 2.0, -1.0;
  const Eigen::Vector2d u(0.7, -0.2);
  auto f = [&](const Eigen::VectorXd& x) -> Eigen::VectorXd { return a * x + b * u; };
  Eigen::VectorXd x = s;
  const int n = 4000;
  const double h = dt / n;
  for (int i = 0; i < n; ++i) {
    const Eigen::VectorXd k1 = f(x), k2 = f(x + 0.5 * h * k1), k3 = f(x + 0.5 * h * k2),
                          k4 = f(x + h * k3);
    x += h / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  CHECK((d.ad * s + d.bd * u - x).norm() < 1e-11);
}

TEST_CASE("growth rate, unsteerable modes and the top-speed bound of each model", "[vehicle]") {
  const double horizon = 30.0, start = 500.0;
  // Single integrator: sqrt 2 max_speed wherever it starts.
  const VehicleDynamics single = VehicleDynamics::SingleIntegrator(10.0);
  CHECK(GrowthRate(single) == 0.0);
  CHECK(TopSpeedBound(single, horizon, start) == Approx(std::sqrt(2.0) * 10.0));
  // Damped double integrator: sqrt 2 a (1 - e^{-c T}) / c, from above by about c h / 2 (the
  // upper sum over 256 samples).
  const VehicleDynamics damped = VehicleDynamics::DoubleIntegrator(2.0, 0.2);
  const double terminal = std::sqrt(2.0) * 2.0 * (1.0 - std::exp(-0.2 * horizon)) / 0.2;
  CHECK(GrowthRate(damped) == 0.0);
  CHECK(TopSpeedBound(damped, horizon, start) >= terminal);
  CHECK(TopSpeedBound(damped, horizon, start) <= 1.02 * terminal);
  // Undamped: the speed grows for the whole horizon, sqrt 2 a T.
  CHECK(TopSpeedBound(VehicleDynamics::DoubleIntegrator(2.0, 0.0), horizon, start) ==
        Approx(std::sqrt(2.0) * 2.0 * horizon).epsilon(1e-9));
  // A drift on the position, p' = a p + b u: |p'| <= a e^{aT} |p0| + sqrt 2 b e^{aT}.
  Eigen::MatrixXd a = 0.1 * Eigen::MatrixXd::Identity(2, 2);
  const VehicleDynamics drift = VehicleDynamics::General(a, 3.0 * Eigen::MatrixXd::Identity(2, 2));
  const double growth = std::exp(0.1 * horizon);
  CHECK(GrowthRate(drift) == Approx(0.1));
  CHECK(TopSpeedBound(drift, horizon, start) >=
        0.1 * growth * start + std::sqrt(2.0) * 3.0 * growth);
  CHECK(TopSpeedBound(drift, horizon, start) <=
        1.02 * (0.1 * growth * start + std::sqrt(2.0) * 3.0 * growth));
  CHECK_FALSE(UnsteerableUnstableMode(drift).has_value());
  // The same drift with B reaching only y: x runs away whatever the input.
  Eigen::MatrixXd b_y = Eigen::MatrixXd::Zero(2, 2);
  b_y(1, 1) = 1.0;
  const auto mode = UnsteerableUnstableMode(VehicleDynamics::General(a, b_y));
  REQUIRE(mode.has_value());
  CHECK(mode->real() == Approx(0.1));
}
