#include "nlopt/nlopt_run.hpp"

#include <nlopt.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <stdexcept>

#include "nlopt/stall_watch.hpp"

namespace sprout::nlopt_detail {
namespace {

using Clock = std::chrono::steady_clock;

bool all_finite(const double* v, std::size_t count) {
  return std::all_of(v, v + count, [](double a) { return std::isfinite(a); });
}

// Why we stopped NLopt ourselves (NLopt then only says "forced stop").
enum class OwnStop { none, max_calls, max_time, interrupted, stalled, non_finite, exception };

// What the callbacks share. Every callback catches everything: an exception that leaves a
// callback reaches the caller of optimize() only as a bare "nlopt failure".
class CallbackState {
 public:
  CallbackState(nlopt::opt& opt, const NloptTask& task, const NloptSettings& settings)
      : opt_(opt),
        flat_(task.flat),
        constraints_(task.constraints),
        rows_(task.rows),
        max_calls_(settings.max_objective_calls),
        seconds_(settings.seconds),
        control_(settings.control),
        constraint_tol_(settings.constraint_tol),
        stall_(settings.stall),
        started_(Clock::now()) {}

  // HUGE_VAL on a stop, so that no algorithm takes the unevaluated point for its best.
  double objective(const double* x, double* grad) noexcept {
    const std::size_t n = flat_.dimension();
    if (grad) std::fill(grad, grad + n, 0.0);
    try {
      if (own_stop_ != OwnStop::none || over_budget()) return HUGE_VAL;
      ++objective_calls_;
      const double f = flat_(x, grad);
      if (!std::isfinite(f) || (grad && !all_finite(grad, n))) {
        stop(OwnStop::non_finite, std::string("the surrogate ") +
                                      (std::isfinite(f) ? "gradient" : "value") +
                                      " is not finite (NaN or inf) at objective call " +
                                      std::to_string(objective_calls_));
        return HUGE_VAL;
      }
      remember_if_best_feasible(x, f);
      watch_for_stall(x, f);
      return f;
    } catch (...) {
      caught("the objective");
    }
    return HUGE_VAL;
  }

  void constraints(unsigned m, double* values, const double* x, double* jacobian) noexcept {
    const std::size_t n = flat_.dimension();
    // On a stop, report "satisfied" so that no algorithm takes a step on stale numbers.
    std::fill(values, values + m, 0.0);
    if (jacobian) std::fill(jacobian, jacobian + m * n, 0.0);
    try {
      if (own_stop_ != OwnStop::none || over_time()) return;
      ++constraint_calls_;
      evaluate_rows(x, values, jacobian);
      if (!all_finite(values, m) || (jacobian && !all_finite(jacobian, m * n))) {
        stop(OwnStop::non_finite, "a constraint is not finite (NaN or inf) at constraint call " +
                                      std::to_string(constraint_calls_));
        return;
      }
      if (last_x_.size() == n && std::equal(x, x + n, last_x_.begin()) &&
          std::all_of(values, values + m, [&](double g) { return g <= constraint_tol_; })) {
        stall_.feasible(last_f_, objective_calls_);
      }
    } catch (...) {
      caught("the constraints");
    }
  }

  OwnStop own_stop() const { return own_stop_; }
  // Why we stopped, in words; for an exception, names where it came from and what it said.
  std::string reason() const {
    if (!error_) return reason_;
    try {
      std::rethrow_exception(error_);
    } catch (const std::exception& e) {
      return reason_ + " threw: " + e.what();
    } catch (...) {
      return reason_ + " threw a non-standard exception";
    }
  }
  std::size_t objective_calls() const { return objective_calls_; }
  std::size_t constraint_calls() const { return constraint_calls_; }
  const std::optional<std::vector<double>>& best_x() const { return best_x_; }
  double best_z() const { return best_z_; }

 private:
  // The rows NLopt sees, out of all of the PathConstraints (which evaluates them all).
  void evaluate_rows(const double* x, double* values, double* jacobian) {
    const std::size_t n = flat_.dimension();
    if (rows_.size() == constraints_->size()) {
      flat_.constraints(*constraints_, x, values, jacobian);
      return;
    }
    all_values_.resize(constraints_->size());
    if (jacobian) all_jacobian_.resize(constraints_->size() * n);
    flat_.constraints(*constraints_, x, all_values_.data(),
                      jacobian ? all_jacobian_.data() : nullptr);
    for (std::size_t r = 0; r < rows_.size(); ++r) {
      values[r] = all_values_[rows_[r]];
      if (jacobian) {
        const double* from = all_jacobian_.data() + rows_[r] * n;
        std::copy(from, from + n, jacobian + r * n);
      }
    }
  }
  bool over_time() {
    if (stop_requested(control_)) {
      stop(OwnStop::interrupted, "the run was interrupted");
      return true;
    }
    if (seconds_ <= 0) return false;
    if (std::chrono::duration<double>(Clock::now() - started_).count() < seconds_) return false;
    stop(OwnStop::max_time, "the time budget ran out");
    return true;
  }
  bool over_budget() {
    if (max_calls_ > 0 && objective_calls_ >= max_calls_) {
      stop(OwnStop::max_calls, "the evaluation budget ran out");
      return true;
    }
    if (stall_.stalled(objective_calls_)) {
      char tolerance[32];
      std::snprintf(tolerance, sizeof tolerance, "%g %%", 100 * stall_.rule().tolerance);
      stop(OwnStop::stalled, std::string("the best feasible surrogate improved by less than ") +
                                 tolerance + " in " + std::to_string(stall_.rule().iterations) +
                                 " objective calls");
      return true;
    }
    return over_time();
  }
  // Without constraints every point counts as feasible; with them, the point's rows decide when
  // they are evaluated (constraints()), so the value waits there with its point.
  void watch_for_stall(const double* x, double f) {
    if (stall_.rule().iterations == 0) return;
    if (!constraints_ || rows_.empty()) {
      stall_.feasible(f, objective_calls_);
      return;
    }
    last_x_.assign(x, x + flat_.dimension());
    last_f_ = f;
  }
  void stop(OwnStop why, std::string reason) {
    if (own_stop_ == OwnStop::none) {
      own_stop_ = why;
      reason_ = std::move(reason);
    }
    opt_.force_stop();
  }
  // Keeps the first exception for after optimize(): NLopt itself must never see it.
  void caught(const char* where) {
    if (error_) return;
    error_ = std::current_exception();
    own_stop_ = OwnStop::none;  // an exception outranks any earlier reason
    stop(OwnStop::exception, where);
  }
  // The exact model has the last word on feasibility. A point whose surrogate beats the best
  // exactly feasible one so far waits in `pending_`; a batch is settled lowest surrogate first,
  // stopping at the first feasible point, so that the exact model runs about once per batch
  // rather than at every improving step. The best is the same as checking every point at once:
  // the lowest surrogate among the exactly feasible points visited, the earliest on a tie.
  void remember_if_best_feasible(const double* x, double f) {
    if (best_x_ && !(f < best_f_)) return;
    pending_.push_back({f, std::vector<double>(x, x + flat_.dimension())});
    if (pending_.size() >= kPendingBatch) settle_pending();
  }

 public:
  // Settles what waits; run_nlopt calls it once more after optimize(). An exception of the exact
  // model is kept as the objective's would be.
  void settle_pending() noexcept {
    try {
      std::stable_sort(pending_.begin(), pending_.end(),
                       [](const Pending& a, const Pending& b) { return a.f < b.f; });
      for (Pending& p : pending_) {
        if (best_x_ && !(p.f < best_f_)) break;
        const double z = flat_.objective().total(flat_.path(p.x.data()));
        if (!std::isfinite(z)) continue;
        best_x_ = std::move(p.x);
        best_f_ = p.f;
        best_z_ = z;
        break;
      }
    } catch (...) {
      caught("the exact objective");
    }
    pending_.clear();
  }

 private:
  struct Pending {
    double f;
    std::vector<double> x;
  };
  static constexpr std::size_t kPendingBatch = 32;
  std::vector<Pending> pending_;

  nlopt::opt& opt_;
  const FlatObjective& flat_;
  const PathConstraints* constraints_;
  const std::vector<std::size_t>& rows_;
  std::vector<double> all_values_, all_jacobian_;
  std::size_t max_calls_;
  double seconds_;
  const RunControl* control_;
  double constraint_tol_;
  StallWatch stall_;
  std::vector<double> last_x_;  // the last objective call's point, and its value (stall rule)
  double last_f_ = 0;
  Clock::time_point started_;
  std::size_t objective_calls_ = 0, constraint_calls_ = 0;
  OwnStop own_stop_ = OwnStop::none;
  std::string reason_;
  std::exception_ptr error_;
  std::optional<std::vector<double>> best_x_;
  double best_f_ = 0, best_z_ = 0;
};

double objective_callback(unsigned /*n*/, const double* x, double* grad, void* data) {
  return static_cast<CallbackState*>(data)->objective(x, grad);
}

void constraints_callback(unsigned m, double* result, unsigned /*n*/, const double* x, double* grad,
                          void* data) {
  static_cast<CallbackState*>(data)->constraints(m, result, x, grad);
}

const char* status_word(nlopt::result r) {
  switch (r) {
    case nlopt::SUCCESS:
      return "success";
    case nlopt::STOPVAL_REACHED:
      return "stopval";
    case nlopt::FTOL_REACHED:
      return "ftol";
    case nlopt::XTOL_REACHED:
      return "xtol";
    case nlopt::MAXEVAL_REACHED:
      return "maxeval";
    case nlopt::MAXTIME_REACHED:
      return "maxtime";
    case nlopt::ROUNDOFF_LIMITED:
      return "roundoff_limited";
    case nlopt::FORCED_STOP:
      return "forced_stop";
    default:
      return "failure";
  }
}

nlopt::algorithm algorithm_named(const std::string& name) {
  const nlopt_algorithm a = nlopt_algorithm_from_string(name.c_str());
  if (static_cast<int>(a) < 0) {
    throw std::invalid_argument("run_nlopt: NLopt has no algorithm '" + name + "'");
  }
  return static_cast<nlopt::algorithm>(a);
}

// Calls optimize() and turns its exceptions back into a status: Debian's 2.7.1 throws for
// roundoff_limited and forced_stop even though x then holds a usable point.
std::string optimize(nlopt::opt& opt, std::vector<double>& x, std::string& note) {
  double f = 0;
  try {
    return status_word(opt.optimize(x, f));
  } catch (const nlopt::roundoff_limited&) {
    return "roundoff_limited";
  } catch (const nlopt::forced_stop&) {
    return "forced_stop";
  } catch (const std::bad_alloc&) {
    note = "NLopt ran out of memory";
  } catch (const std::exception& e) {
    note = std::string("NLopt failed: ") + e.what();
  }
  return "failure";
}

}  // namespace

NloptOutcome run_nlopt(const NloptSettings& settings, NloptTask task) {
  const unsigned n = static_cast<unsigned>(task.flat.dimension());
  // Constructed in place and never copied: a copy's callbacks would still point at this one.
  nlopt::opt opt(algorithm_named(settings.algorithm), n);
  CallbackState state(opt, task, settings);
  opt.set_min_objective(objective_callback, &state);
  if (task.constraints && !task.rows.empty()) {
    opt.add_inequality_mconstraint(constraints_callback, &state,
                                   std::vector<double>(task.rows.size(), settings.constraint_tol));
  }
  const std::vector<double>& lo = task.bounds.lower;
  const std::vector<double>& hi = task.bounds.upper;
  opt.set_lower_bounds(lo);
  opt.set_upper_bounds(hi);
  opt.set_xtol_rel(settings.xtol_rel);
  opt.set_ftol_rel(settings.ftol_rel);
  if (settings.max_objective_calls > 0) {
    opt.set_maxeval(
        static_cast<int>(std::min<std::size_t>(settings.max_objective_calls, 1u << 30)));
  }
  if (settings.seconds > 0) opt.set_maxtime(settings.seconds);
  if (settings.initial_step > 0) opt.set_initial_step(settings.initial_step);
  if (settings.dual_ftol_rel > 0) opt.set_param("dual_ftol_rel", settings.dual_ftol_rel);
  // NLopt refuses a start outside the bounds; a seed's control points may lie outside them.
  for (unsigned i = 0; i < n; ++i) task.x0[i] = std::clamp(task.x0[i], lo[i], hi[i]);

  NloptOutcome out;
  out.final_x = std::move(task.x0);
  out.status = optimize(opt, out.final_x, out.note);
  state.settle_pending();
  switch (state.own_stop()) {
    case OwnStop::none:
      break;
    case OwnStop::max_calls:
      out.status = "maxeval";
      break;
    case OwnStop::max_time:
      out.status = "maxtime";
      break;
    case OwnStop::interrupted:
      out.status = "interrupted";
      break;
    case OwnStop::stalled:
      out.status = "stalled";
      out.note = state.reason();
      break;
    case OwnStop::non_finite:
    case OwnStop::exception:
      out.status = "failure";
      out.fault = state.reason();
      break;
  }
  out.best_feasible_x = state.best_x();
  out.best_feasible_z = state.best_z();
  out.objective_calls = state.objective_calls();
  out.constraint_calls = state.constraint_calls();
  return out;
}

}  // namespace sprout::nlopt_detail
