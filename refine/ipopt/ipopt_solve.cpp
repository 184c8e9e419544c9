#include "ipopt/ipopt_solve.hpp"

#include <algorithm>
#include <chrono>
#include <climits>
#include <exception>
#include <mutex>

#include "ipopt/ipopt_include.hpp"
#include "ipopt/ipopt_path_nlp.hpp"
#include "ipopt/ipopt_status.hpp"

namespace sprout::ipopt {
namespace {

// Debian's Ipopt 3.11 uses the sequential MUMPS (with its MPI stub), which is not reentrant: two
// solves at once in one process crash inside it. Every solve in the process takes this lock.
std::mutex& solve_mutex() {
  static std::mutex m;
  return m;
}

void set_options(Ipopt::OptionsList& o, const SolveSettings& s) {
  // The application has no console journal at all (constructed with false), so nothing can reach
  // stdout; these keep it quiet even if a journal were added later.
  o.SetIntegerValue("print_level", 0);
  o.SetStringValue("sb", "yes");  // the banner is printed at J_INSUPPRESSIBLE, whatever the level
  o.SetStringValue("print_user_options", "no");
  o.SetStringValue("hessian_approximation", "limited-memory");
  o.SetNumericValue("tol", s.tol);
  o.SetIntegerValue("max_iter", static_cast<Ipopt::Index>(std::min<std::size_t>(
                                    std::max<std::size_t>(s.max_iter, 1), INT_MAX)));
  o.SetNumericValue("nlp_lower_bound_inf", -1e19);
}

void read_run(const PathNlp& nlp, Ipopt::ApplicationReturnStatus app_status, SolveOutcome& out) {
  out.iterations = nlp.iterations();
  out.evaluations = nlp.evaluations();
  if (!nlp.fault().empty()) {
    out.status = "failure";
    out.message = nlp.fault();
    out.failed = true;
    return;
  }
  out.final_x = nlp.final_x();
  out.best_feasible = nlp.best_feasible_x();
  if (nlp.stop_reason() != StopReason::none) {
    out.status = nlp.stop_reason() == StopReason::stalled       ? "stalled"
                 : nlp.stop_reason() == StopReason::interrupted ? "interrupted"
                                                                : "stopped_by_callback";
    out.message = "Ipopt stopped: " + nlp.stop_message();
    return;
  }
  out.status = nlp.solver_return() ? status_word(*nlp.solver_return()) : status_word(app_status);
  if (out.status != "success") out.message = "Ipopt ended with status " + out.status;
}

}  // namespace

SolveOutcome solve(const FlatObjective& objective, const PathConstraints& constraints,
                   const std::vector<double>& start, const SolveSettings& settings) {
  SolveOutcome out;
  const std::lock_guard<std::mutex> lock(solve_mutex());
  // The budget starts once this solve holds the lock: time spent waiting is not its own.
  RunLimits limits;
  limits.evaluations = settings.max_evaluations;
  limits.seconds = settings.max_seconds;
  limits.control = settings.control;
  limits.started = std::chrono::steady_clock::now();
  limits.stall_iterations = settings.stall_iterations;
  limits.stall_target = settings.seed_z;
  try {
    // Ipopt owns what a SmartPtr holds; `nlp` stays readable while `problem` keeps it alive.
    auto* nlp =
        new PathNlp(objective, constraints, formulate(objective, constraints), start, limits);
    const Ipopt::SmartPtr<Ipopt::TNLP> problem = nlp;
    // A fresh application per solve: 3.11 keeps state between OptimizeTNLP calls.
    const Ipopt::SmartPtr<Ipopt::IpoptApplication> app =
        new Ipopt::IpoptApplication(/*create_console_out=*/false);
    set_options(*app->Options(), settings);
    // An empty file name: read no ipopt.opt from the working directory.
    Ipopt::ApplicationReturnStatus status = app->Initialize(std::string());
    if (status != Ipopt::Solve_Succeeded) {
      out.status = status_word(status);
      out.message = "Ipopt refused its options (" + out.status + ")";
      out.failed = true;
      return out;
    }
    status = app->OptimizeTNLP(problem);
    read_run(*nlp, status, out);
  } catch (const std::exception& e) {
    out = SolveOutcome{};
    out.status = "failure";
    out.message = std::string("Ipopt threw: ") + e.what();
    out.failed = true;
  } catch (...) {
    // Ipopt's own exceptions (IpoptException) do not derive from std::exception.
    out = SolveOutcome{};
    out.status = "failure";
    out.message = "Ipopt threw an exception";
    out.failed = true;
  }
  return out;
}

}  // namespace sprout::ipopt
