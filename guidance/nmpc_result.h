#pragma once
// What a solve reports: a status instead of exceptions in the hot path, and its effort.

namespace standoff::guidance {

enum class SolveStatus {
  Converged,       // gradient (projected on the box) or cost decrease below tolerance
  MaxIterations,   // iteration cap reached; the result is the best point found
  StepTooSmall,    // no decrease found any more (step or damping limit); best point returned
  InvalidProblem,  // sizes do not match the horizon; controls left untouched
};

const char* toString(SolveStatus status);

struct NmpcResult {
  SolveStatus status = SolveStatus::InvalidProblem;
  double cost = 0.0;          // J at the returned controls
  double initial_cost = 0.0;  // J at the (projected) warm start
  int iterations = 0;         // outer iterations
  int cost_evaluations = 0;   // rollouts, including rejected trial steps
};

}  // namespace standoff::guidance
