#include "ipopt/ipopt_status.hpp"

namespace sprout::ipopt {

const char* status_word(Ipopt::SolverReturn status) {
  switch (status) {
    case Ipopt::SUCCESS:
      return "success";
    case Ipopt::MAXITER_EXCEEDED:
      return "max_iter";
    case Ipopt::CPUTIME_EXCEEDED:
      return "max_cpu_time";
    case Ipopt::STOP_AT_TINY_STEP:
      return "tiny_step";
    case Ipopt::STOP_AT_ACCEPTABLE_POINT:
      return "acceptable";
    case Ipopt::LOCAL_INFEASIBILITY:
      return "infeasible";
    case Ipopt::USER_REQUESTED_STOP:
      return "stopped_by_callback";
    case Ipopt::FEASIBLE_POINT_FOUND:
      return "feasible_point_found";
    case Ipopt::DIVERGING_ITERATES:
      return "diverging";
    case Ipopt::RESTORATION_FAILURE:
      return "restoration_failed";
    case Ipopt::ERROR_IN_STEP_COMPUTATION:
      return "step_computation_error";
    case Ipopt::INVALID_NUMBER_DETECTED:
      return "invalid_number";
    case Ipopt::TOO_FEW_DEGREES_OF_FREEDOM:
      return "too_few_degrees_of_freedom";
    case Ipopt::INVALID_OPTION:
      return "invalid_option";
    case Ipopt::OUT_OF_MEMORY:
      return "out_of_memory";
    case Ipopt::INTERNAL_ERROR:
      return "internal_error";
    default:
      return "failure";
  }
}

const char* status_word(Ipopt::ApplicationReturnStatus status) {
  switch (status) {
    case Ipopt::Solve_Succeeded:
      return "success";
    case Ipopt::Solved_To_Acceptable_Level:
      return "acceptable";
    case Ipopt::Infeasible_Problem_Detected:
      return "infeasible";
    case Ipopt::Search_Direction_Becomes_Too_Small:
      return "tiny_step";
    case Ipopt::Diverging_Iterates:
      return "diverging";
    case Ipopt::User_Requested_Stop:
      return "stopped_by_callback";
    case Ipopt::Feasible_Point_Found:
      return "feasible_point_found";
    case Ipopt::Maximum_Iterations_Exceeded:
      return "max_iter";
    case Ipopt::Restoration_Failed:
      return "restoration_failed";
    case Ipopt::Error_In_Step_Computation:
      return "step_computation_error";
    case Ipopt::Maximum_CpuTime_Exceeded:
      return "max_cpu_time";
    case Ipopt::Not_Enough_Degrees_Of_Freedom:
      return "too_few_degrees_of_freedom";
    case Ipopt::Invalid_Problem_Definition:
      return "invalid_problem";
    case Ipopt::Invalid_Option:
      return "invalid_option";
    case Ipopt::Invalid_Number_Detected:
      return "invalid_number";
    case Ipopt::Insufficient_Memory:
      return "out_of_memory";
    case Ipopt::Internal_Error:
      return "internal_error";
    default:  // Unrecoverable_Exception, NonIpopt_Exception_Thrown
      return "failure";
  }
}

}  // namespace sprout::ipopt
