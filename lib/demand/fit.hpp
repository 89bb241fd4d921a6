#pragma once
// The de-duplicated fit of route flows: per count interval, non-negative flows per candidate
// route whose movement totals match the counts, with a GEH-like weight on each error and a
// small price per vehicle so that among equally good fits the one with fewer, longer trips
// wins (the paper's "refine the number of routes to avoid duplicated counts").
//
// Built once (FitProblem), solved many times (solve): the calibration loop re-fits with
// corrected targets without rebuilding routes or incidence.
#include "counts/counts.hpp"
#include "demand/candidates.hpp"

#include <Eigen/Dense>
#include <Eigen/SparseCore>

#include <vector>

namespace crossroads::demand {

struct NnlsOptions {
    int max_iterations = 0;  // outer iterations; 0 = 3 x number of columns
    // Tikhonov term added to the normal equations of the passive set, relative to their mean
    // diagonal. It keeps them solvable when routes are linear combinations of each other
    // (a long route = two short ones) and changes the answer by far less than a vehicle.
    double ridge = 1e-9;
    // Every variable with a positive dual whose rows no stronger one touches enters at once,
    // instead of the strongest alone (false: Lawson-Hanson's one at a time). Routes through
    // different movements do not compete for the same counts, so a long corridor's fit takes a
    // few passive-set solves where it took one per route (48 signals, a day of random counts:
    // 1,199 outer iterations instead of 20,700). The optimum is the same; where two route
    // splits are equally good, the one chosen can differ.
    bool batch_entering = true;
};

struct NnlsResult {
    Eigen::VectorXd x;
    int iterations = 0;
    bool converged = false;
};

// Lawson-Hanson active-set NNLS (Lawson & Hanson, "Solving Least Squares Problems", 1974,
// ch. 23) extended by a linear term:
//     minimise  sum_i w_i (A x - b)_i^2 + penalty * sum_j x_j   subject to x >= 0.
// Since x >= 0, sum_j x_j is the L1 norm, so the problem stays a convex QP and the
// Karush-Kuhn-Tucker test of Lawson-Hanson applies with the gradient shifted by penalty / 2.
// `start` (a guess at which variables are positive, e.g. the previous count interval's routes
// in use; size a.cols(), or empty) starts the passive set there instead of empty: the answer
// passes the same optimality test, in a few iterations instead of one per positive variable.
// With `batch_entering` each outer iteration lets several variables enter (see NnlsOptions);
// those the passive solution does not keep positive leave again before the step, except the
// strongest, so each outer iteration still lowers the objective and the search ends.
NnlsResult nnls(const Eigen::MatrixXd& a, const Eigen::VectorXd& b, const Eigen::VectorXd& w, double penalty,
                const NnlsOptions& options = {}, const std::vector<char>& start = {});
NnlsResult nnls(const Eigen::SparseMatrix<double>& a, const Eigen::VectorXd& b, const Eigen::VectorXd& w,
                double penalty, const NnlsOptions& options = {}, const std::vector<char>& start = {});

struct FitProblem {
    std::vector<Route> routes;
    std::vector<size_t> rows;                 // movement rows (MovementTable indices), one equation each
    Eigen::MatrixXd incidence;                // rows x routes: 1 when the route makes the movement
    std::vector<counts::Interval> intervals;  // the count intervals, sorted
    // Free-flow seconds from a route's first edge to each movement it makes (rows x routes);
    // empty: every movement is counted in the interval its vehicles entered.
    Eigen::MatrixXd delay;
};

struct FitOptions {
    // Price per vehicle in the objective, in units of the weighted squared error. It only has
    // to break ties; at 1e-3 a route's fitted movements fall short of their counts by about
    // 0.05% (far below one vehicle at any count level).
    double penalty = 1e-3;
    NnlsOptions nnls;
    // Start each interval's search from the routes the interval before used (nnls' `start`).
    bool warm_start = true;
};

struct FitSolution {
    Eigen::MatrixXd flows;   // routes x intervals, vehicles entering per interval
    Eigen::MatrixXd fitted;  // rows x intervals, vehicles making each movement per interval
    int iterations = 0;      // summed over intervals
    bool converged = true;
};

// Builds the problem from candidate routes: incidence from route_movements; with
// travel_time_shift, the free-flow delay (length / speed of the edges up to the movement).
FitProblem make_problem(const net::Network& net, const CandidateSet& candidates,
                        const std::vector<counts::Interval>& intervals, bool travel_time_shift);

// targets: rows x intervals (NaN where a movement was not counted in an interval);
// weights: the same shape (0 where not counted). Intervals are solved in time order: with a
// delay, vehicles that entered in an earlier interval and reach a movement in a later one
// are subtracted from that later interval's targets before it is solved.
FitSolution solve(const FitProblem& problem, const Eigen::MatrixXd& targets, const Eigen::MatrixXd& weights,
                  const FitOptions& options = {});

// GEH-like weights: 1 / max(c, 1) for counted cells, 0 for NaN.
Eigen::MatrixXd geh_weights(const Eigen::MatrixXd& targets);

// Movement totals per interval that given route flows produce (with the problem's delays).
Eigen::MatrixXd movement_flows(const FitProblem& problem, const Eigen::MatrixXd& flows);

}  // namespace crossroads::demand
