#include "optimal_control/direct_nlp.hpp"

#include <IpIpoptApplication.hpp>
#include <IpTNLP.hpp>

#include <algorithm>
#include <mutex>
#include <string>

namespace trackcover::planners {
namespace {

using Ipopt::Index;
using Ipopt::Number;

class DirectNlp : public Ipopt::TNLP {
 public:
  DirectNlp(const ControlProblem& problem, std::span<const Eigen::VectorXd> initial_states,
            const ControlPlan& guess, std::vector<PairStep> pairs)
      : problem_(problem),
        initial_(initial_states.begin(), initial_states.end()),
        guess_(guess),
        pairs_(std::move(pairs)) {
    const int n = problem.NumVehicles();
    offset_.resize(n + 1, 0);
    for (int i = 0; i < n; ++i) {
      const int nx = problem.Dynamics(i).ad.rows();
      offset_[i + 1] = offset_[i] + problem.NumSteps() * (nx + 2);
    }
  }

  ControlPlan solution;
  int iterations = 0;
  bool solved = false;

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override {
    const int vehicles = problem_.NumVehicles();
    const int steps = problem_.NumSteps();
    n = offset_[vehicles];
    m = 0;
    nnz_jac_g = 0;
    for (int i = 0; i < vehicles; ++i) {
      const int nx = Nx(i);
      m += steps * nx;
      // Row block k: I on s_{k+1}, -A_d on s_k (k > 0), -B_d on u_k.
      nnz_jac_g += steps * (nx + 2 * nx) + (steps - 1) * nx * nx;
    }
    m += static_cast<Index>(pairs_.size());
    for (const PairStep& p : pairs_) nnz_jac_g += PairColumns(p, nullptr);
    nnz_h_lag = 0;
    index_style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l,
                       Number* g_u) override {
    std::fill(x_l, x_l + n, -2e19);
    std::fill(x_u, x_u + n, 2e19);
    for (int i = 0; i < problem_.NumVehicles(); ++i) {
      for (int k = 0; k < problem_.NumSteps(); ++k) {
        for (int c = 0; c < 2; ++c) {
          x_l[U(i, k) + c] = -1.0;
          x_u[U(i, k) + c] = 1.0;
        }
      }
    }
    const Index dynamics_rows = m - static_cast<Index>(pairs_.size());
    std::fill(g_l, g_l + dynamics_rows, 0.0);
    std::fill(g_u, g_u + dynamics_rows, 0.0);
    std::fill(g_l + dynamics_rows, g_l + m, -2e19);
    std::fill(g_u + dynamics_rows, g_u + m, 0.0);
    return true;
  }

  bool get_starting_point(Index, bool, Number* x, bool, Number*, Number*, Index, bool,
                          Number*) override {
    for (int i = 0; i < problem_.NumVehicles(); ++i) {
      const sim::DiscreteDynamics& d = problem_.Dynamics(i);
      Eigen::VectorXd s = initial_[i];
      for (int k = 0; k < problem_.NumSteps(); ++k) {
        x[U(i, k)] = guess_[k][i].x();
        x[U(i, k) + 1] = guess_[k][i].y();
        s = d.ad * s + d.bd * guess_[k][i];
        for (int c = 0; c < Nx(i); ++c) x[S(i, k) + c] = s[c];
      }
    }
    return true;
  }

  bool eval_f(Index, const Number* x, bool, Number& value) override {
    value = -Objective(x, nullptr);
    return true;
  }

  bool eval_grad_f(Index n, const Number* x, bool, Number* grad) override {
    std::fill(grad, grad + n, 0.0);
    Objective(x, grad);
    for (Index j = 0; j < n; ++j) grad[j] = -grad[j];
    return true;
  }

  bool eval_g(Index, const Number* x, bool, Index, Number* g) override {
    Index row = 0;
    for (int i = 0; i < problem_.NumVehicles(); ++i) {
      const sim::DiscreteDynamics& d = problem_.Dynamics(i);
      const int nx = Nx(i);
      for (int k = 0; k < problem_.NumSteps(); ++k) {
        const Eigen::Map<const Eigen::VectorXd> next(x + S(i, k), nx);
        const Eigen::VectorXd previous =
            k == 0 ? initial_[i]
                   : Eigen::VectorXd(Eigen::Map<const Eigen::VectorXd>(x + S(i, k - 1), nx));
        const Eigen::Map<const Eigen::Vector2d> u(x + U(i, k));
        const Eigen::VectorXd residual = next - d.ad * previous - d.bd * u;
        for (int c = 0; c < nx; ++c) g[row++] = residual[c];
      }
    }
    // c_il against the distance the pair is held to there: r_i + r_l, or less while a pair that
    // starts too close parts (ControlProblem::Required), as VIM's constraints are.
    const int h = problem_.SeparationSubsteps();
    for (const PairStep& p : pairs_) {
      const double r = problem_.Required(p.k * h + p.j, p.i, p.l);
      g[row++] = r * r - (PairPosition(x, p.i, p) - PairPosition(x, p.l, p)).squaredNorm();
    }
    return true;
  }

  bool eval_jac_g(Index, const Number* x, bool, Index, Index, Index* rows, Index* cols,
                  Number* values) override {
    Index e = 0;
    Index row = 0;
    // Structure on the first call (values == nullptr), values on later ones, in one order.
    const auto put = [&](Index col, double v) {
      if (values == nullptr) {
        rows[e] = row;
        cols[e] = col;
      } else {
        values[e] = v;
      }
      ++e;
    };
    for (int i = 0; i < problem_.NumVehicles(); ++i) {
      const sim::DiscreteDynamics& d = problem_.Dynamics(i);
      const int nx = Nx(i);
      for (int k = 0; k < problem_.NumSteps(); ++k) {
        for (int c = 0; c < nx; ++c, ++row) {
          put(S(i, k) + c, 1.0);
          if (k > 0) {
            for (int q = 0; q < nx; ++q) put(S(i, k - 1) + q, -d.ad(c, q));
          }
          put(U(i, k), -d.bd(c, 0));
          put(U(i, k) + 1, -d.bd(c, 1));
        }
      }
    }
    std::vector<std::pair<Index, double>> entries;  // one pair's, reused
    for (const PairStep& p : pairs_) {
      const Eigen::Vector2d diff =
          values == nullptr ? Eigen::Vector2d::Zero()
                            : Eigen::Vector2d(PairPosition(x, p.i, p) - PairPosition(x, p.l, p));
      entries.clear();
      PairColumns(p, &entries, diff);
      for (const auto& [col, v] : entries) put(col, v);
      ++row;
    }
    return true;
  }

  void finalize_solution(Ipopt::SolverReturn status, Index, const Number* x, const Number*,
                         const Number*, Index, const Number*, const Number*, Number,
                         const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    solved = status == Ipopt::SUCCESS || status == Ipopt::STOP_AT_ACCEPTABLE_POINT;
    solution.assign(problem_.NumSteps(), std::vector<Eigen::Vector2d>(problem_.NumVehicles()));
    for (int i = 0; i < problem_.NumVehicles(); ++i) {
      for (int k = 0; k < problem_.NumSteps(); ++k) {
        solution[k][i] = Eigen::Vector2d(x[U(i, k)], x[U(i, k) + 1]).cwiseMax(-1.0).cwiseMin(1.0);
      }
    }
  }

  bool intermediate_callback(Ipopt::AlgorithmMode, Index iteration, Number, Number, Number, Number,
                             Number, Number, Number, Number, Index, const Ipopt::IpoptData*,
                             Ipopt::IpoptCalculatedQuantities*) override {
    iterations = iteration;
    return true;
  }

 private:
  int Nx(int i) const { return static_cast<int>(problem_.Dynamics(i).ad.rows()); }
  // Vehicle i's block: per step k, its state s_{k+1} (nx) then its control u_k (2).
  Index S(int i, int k) const { return offset_[i] + k * (Nx(i) + 2); }
  Index U(int i, int k) const { return S(i, k) + Nx(i); }
  Eigen::Vector2d Position(const Number* x, int i, int k) const {
    return {x[S(i, k)], x[S(i, k) + 1]};
  }
  bool AtStepEnd(const PairStep& p) const { return p.j == problem_.SeparationSubsteps() - 1; }
  // Vehicle i's position at the pair's time: a state variable at the interval's end, else
  // A_j s_k + B_j u_k of the interval's start state and its control.
  Eigen::Vector2d PairPosition(const Number* x, int i, const PairStep& p) const {
    if (AtStepEnd(p)) return Position(x, i, p.k);
    const sim::DiscreteDynamics& d = problem_.PartialDynamics(i, p.j);
    const Eigen::VectorXd start =
        p.k == 0 ? initial_[i]
                 : Eigen::VectorXd(Eigen::Map<const Eigen::VectorXd>(x + S(i, p.k - 1), Nx(i)));
    const Eigen::Map<const Eigen::Vector2d> u(x + U(i, p.k));
    return (d.ad * start + d.bd * u).head<2>();
  }
  // The constraint's Jacobian entries (column, value) with diff = s_i - s_l at its time, in a
  // fixed order; returns how many there are.
  Index PairColumns(const PairStep& p, std::vector<std::pair<Index, double>>* entries,
                    const Eigen::Vector2d& diff = Eigen::Vector2d::Zero()) const {
    Index count = 0;
    for (const auto& [vehicle, sign] : {std::pair{p.i, -2.0}, std::pair{p.l, 2.0}}) {
      // dc/ds = sign * diff^T C, C the position rows of the state.
      if (AtStepEnd(p)) {
        if (entries) {
          entries->push_back({S(vehicle, p.k), sign * diff.x()});
          entries->push_back({S(vehicle, p.k) + 1, sign * diff.y()});
        }
        count += 2;
        continue;
      }
      const sim::DiscreteDynamics& d = problem_.PartialDynamics(vehicle, p.j);
      const Eigen::RowVectorXd via_state = sign * diff.transpose() * d.ad.topRows<2>();
      const Eigen::RowVector2d via_control = sign * diff.transpose() * d.bd.topRows<2>();
      if (p.k > 0) {
        for (int q = 0; q < Nx(vehicle); ++q) {
          if (entries) entries->push_back({S(vehicle, p.k - 1) + q, via_state[q]});
          ++count;
        }
      }
      if (entries) {
        entries->push_back({U(vehicle, p.k), via_control.x()});
        entries->push_back({U(vehicle, p.k) + 1, via_control.y()});
      }
      count += 2;
    }
    return count;
  }

  // Phi without the penalty: (1/K) sum_k [sum_i P_d - alpha |u_k|^2]; adds dPhi/dx to grad.
  double Objective(const Number* x, Number* grad) const {
    const int steps = problem_.NumSteps();
    const double inv_k = 1.0 / steps;
    double total = 0.0;
    for (int i = 0; i < problem_.NumVehicles(); ++i) {
      for (int k = 0; k < steps; ++k) {
        Eigen::Vector2d g;
        total += problem_.Pd(k, i, Position(x, i, k), grad ? &g : nullptr);
        const Eigen::Vector2d u(x[U(i, k)], x[U(i, k) + 1]);
        total -= problem_.Alpha() * u.squaredNorm();
        if (grad) {
          grad[S(i, k)] += inv_k * g.x();
          grad[S(i, k) + 1] += inv_k * g.y();
          grad[U(i, k)] -= inv_k * 2.0 * problem_.Alpha() * u.x();
          grad[U(i, k) + 1] -= inv_k * 2.0 * problem_.Alpha() * u.y();
        }
      }
    }
    return inv_k * total;
  }

  const ControlProblem& problem_;
  std::vector<Eigen::VectorXd> initial_;
  const ControlPlan& guess_;
  std::vector<PairStep> pairs_;
  std::vector<Index> offset_;
};

// Debian's Ipopt solves its linear systems with sequential MUMPS, which keeps process-wide
// state (its load-balancing buffers, DMUMPS_LOAD_INIT): two solves at once on two threads
// crash it ("PB allocation in DMUMPS_LOAD_INIT"). So Ipopt runs one solve at a time in a
// process; this lock guards that library, not data of ours, and the other planners of a
// Monte-Carlo run keep their threads.
std::mutex& IpoptLock() {
  static std::mutex lock;
  return lock;
}

// ApplicationReturnStatus by its name in IpReturnCodes_inc.h.
std::string StatusName(Ipopt::ApplicationReturnStatus status) {
  switch (status) {
    case Ipopt::Solve_Succeeded:
      return "Solve_Succeeded";
    case Ipopt::Solved_To_Acceptable_Level:
      return "Solved_To_Acceptable_Level";
    case Ipopt::Infeasible_Problem_Detected:
      return "Infeasible_Problem_Detected";
    case Ipopt::Search_Direction_Becomes_Too_Small:
      return "Search_Direction_Becomes_Too_Small";
    case Ipopt::Diverging_Iterates:
      return "Diverging_Iterates";
    case Ipopt::User_Requested_Stop:
      return "User_Requested_Stop";
    case Ipopt::Feasible_Point_Found:
      return "Feasible_Point_Found";
    case Ipopt::Maximum_Iterations_Exceeded:
      return "Maximum_Iterations_Exceeded";
    case Ipopt::Restoration_Failed:
      return "Restoration_Failed";
    case Ipopt::Error_In_Step_Computation:
      return "Error_In_Step_Computation";
    case Ipopt::Maximum_CpuTime_Exceeded:
      return "Maximum_CpuTime_Exceeded";
    case Ipopt::Not_Enough_Degrees_Of_Freedom:
      return "Not_Enough_Degrees_Of_Freedom";
    case Ipopt::Invalid_Problem_Definition:
      return "Invalid_Problem_Definition";
    case Ipopt::Invalid_Option:
      return "Invalid_Option";
    case Ipopt::Invalid_Number_Detected:
      return "Invalid_Number_Detected";
    case Ipopt::Unrecoverable_Exception:
      return "Unrecoverable_Exception";
    case Ipopt::NonIpopt_Exception_Thrown:
      return "NonIpopt_Exception_Thrown";
    case Ipopt::Insufficient_Memory:
      return "Insufficient_Memory";
    case Ipopt::Internal_Error:
      return "Internal_Error";
  }
  return "Ipopt status " + std::to_string(static_cast<int>(status));
}

}  // namespace

DirectResult SolveDirect(const ControlProblem& problem, const ControlPlan& initial,
                         const DirectSettings& settings) {
  return SolveByConstraintGeneration(
      problem, initial, settings,
      [&](const ControlPlan& guess, const std::vector<PairStep>& pairs, double seconds,
          double objective_scale) {
        DirectRound round;
        const std::lock_guard ipopt_lock(IpoptLock());
        Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
        app->Options()->SetIntegerValue("print_level", 0);
        app->Options()->SetStringValue("sb", "yes");
        app->Options()->SetStringValue("hessian_approximation", "limited-memory");
        app->Options()->SetIntegerValue("max_iter", settings.max_iterations);
        app->Options()->SetNumericValue("tol", settings.tolerance);
        app->Options()->SetNumericValue("max_cpu_time", seconds);
        app->Options()->SetStringValue("mu_strategy", "adaptive");
        app->Options()->SetNumericValue("obj_scaling_factor", objective_scale);
        const Ipopt::ApplicationReturnStatus init = app->Initialize();
        if (init != Ipopt::Solve_Succeeded) {
          round.status = StatusName(init);
          return round;
        }
        auto* nlp = new DirectNlp(problem, problem.InitialStates(), guess, pairs);
        Ipopt::SmartPtr<Ipopt::TNLP> handle = nlp;
        round.status = StatusName(app->OptimizeTNLP(handle));
        round.iterations = nlp->iterations;
        round.solved = nlp->solved;
        round.controls = nlp->solution;
        return round;
      });
}

}  // namespace trackcover::planners
