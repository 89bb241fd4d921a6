#include "demand/fit.hpp"

#include <Eigen/Sparse>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace crossroads::demand {

namespace {

// Problems up to this many routes are solved with dense matrices, larger ones with sparse ones.
constexpr Eigen::Index kDenseColumns = 1024;

std::vector<Eigen::Index> passive_indices(const std::vector<char>& passive) {
    std::vector<Eigen::Index> p;
    for (size_t j = 0; j < passive.size(); ++j)
        if (passive[j]) p.push_back(static_cast<Eigen::Index>(j));
    return p;
}

// The rows (movements) each column (route) has a nonzero in: what the batches of
// entering_variables compare.
using ColumnRows = std::vector<std::vector<Eigen::Index>>;

ColumnRows column_rows(const Eigen::SparseMatrix<double>& a) {
    ColumnRows rows(static_cast<size_t>(a.cols()));
    for (Eigen::Index j = 0; j < a.outerSize(); ++j)
        for (Eigen::SparseMatrix<double>::InnerIterator it(a, j); it; ++it)
            if (it.value() != 0) rows[static_cast<size_t>(j)].push_back(it.row());
    return rows;
}

// The variables that enter the passive set: those with a dual above `tol` that are neither
// passive nor blocked, taken in falling order of their dual. Lawson-Hanson takes the first
// alone. With `rows`, every further one whose rows none taken before it touches enters too:
// routes through different movements do not compete for the same counts, so each is the step
// Lawson-Hanson would take on its own part of the corridor, and a long corridor whose routes in
// use change by hundreds between two intervals needs a few passive-set solves, not hundreds.
std::vector<Eigen::Index> entering_variables(const Eigen::VectorXd& dual, const std::vector<char>& passive,
                                             const std::vector<char>& blocked, double tol, const ColumnRows* rows,
                                             Eigen::Index n_rows) {
    std::vector<Eigen::Index> candidates;
    for (Eigen::Index j = 0; j < dual.size(); ++j)
        if (!passive[j] && !blocked[j] && dual(j) > tol) candidates.push_back(j);
    // The first of equal duals is the lowest index, as Lawson-Hanson's scan finds it.
    std::stable_sort(candidates.begin(), candidates.end(),
                     [&](Eigen::Index i, Eigen::Index j) { return dual(i) > dual(j); });
    if (candidates.empty()) return {};
    if (!rows) return {candidates.front()};
    std::vector<char> touched(static_cast<size_t>(n_rows), 0);
    std::vector<Eigen::Index> entering;
    for (Eigen::Index j : candidates) {
        const auto& own = (*rows)[static_cast<size_t>(j)];
        if (std::any_of(own.begin(), own.end(), [&](Eigen::Index i) { return touched[static_cast<size_t>(i)]; }))
            continue;
        for (Eigen::Index i : own) touched[static_cast<size_t>(i)] = 1;
        entering.push_back(j);
    }
    return entering;
}

// Lawson-Hanson's inner loop: solve on the passive set; while the solution z has a component at
// or below zero, step from x towards z until the first passive variable reaches zero and drop it.
// Returns true when it ends on a passive set whose solution is positive (x is that solution),
// otherwise whether x moved at all.
template <class SolvePassive>
bool inner_loop(Eigen::VectorXd& x, std::vector<char>& passive, Eigen::Index strongest, SolvePassive&& solve_passive) {
    bool moved = false;
    const auto n = static_cast<int>(x.size());
    for (int inner = 0; inner <= n; ++inner) {
        std::vector<Eigen::Index> p = passive_indices(passive);
        Eigen::VectorXd z = solve_passive(p);
        if ((z.array() > 1e-12).all()) {
            for (size_t k = 0; k < p.size(); ++k) x(p[k]) = z(static_cast<Eigen::Index>(k));
            return true;
        }
        // A variable that just entered (still at zero) whose solution is not positive leaves
        // again, and the others are solved for without it: a step from it would have length zero.
        // The strongest one stays. Alone, Lawson-Hanson's theorem gives it a positive solution;
        // so if the others that entered with it hold it at or below zero, they all leave, and
        // the search never returns to the passive set it started from.
        std::vector<size_t> others_at_zero, others_not_positive;
        bool strongest_not_positive = false;
        for (size_t k = 0; k < p.size(); ++k) {
            if (x(p[k]) != 0) continue;
            const bool positive = z(static_cast<Eigen::Index>(k)) > 1e-12;
            if (p[k] == strongest) {
                strongest_not_positive = !positive;
                continue;
            }
            others_at_zero.push_back(k);
            if (!positive) others_not_positive.push_back(k);
        }
        std::vector<size_t> leaving = others_not_positive;
        if (leaving.empty() && strongest_not_positive) leaving = others_at_zero;
        for (size_t k : leaving) passive[static_cast<size_t>(p[k])] = 0;
        if (!leaving.empty()) continue;
        double alpha = 1.0;
        for (size_t k = 0; k < p.size(); ++k) {
            double zk = z(static_cast<Eigen::Index>(k)), xk = x(p[k]);
            if (zk <= 1e-12) alpha = std::min(alpha, xk / (xk - zk));
        }
        for (size_t k = 0; k < p.size(); ++k) {
            double& xk = x(p[k]);
            xk += alpha * (z(static_cast<Eigen::Index>(k)) - xk);
            if (xk <= 1e-12) {
                xk = 0;
                passive[static_cast<size_t>(p[k])] = 0;
            }
        }
        if (alpha > 0) moved = true;
    }
    return moved;
}

// A feasible start from a guessed passive set: solve on it and drop every variable the
// solution does not keep positive, until it keeps them all (each round drops at least one).
template <class SolvePassive>
void warm_start(Eigen::VectorXd& x, std::vector<char>& passive, SolvePassive&& solve_passive) {
    for (;;) {
        std::vector<Eigen::Index> p = passive_indices(passive);
        if (p.empty()) return;
        Eigen::VectorXd z = solve_passive(p);
        bool kept_all = true;
        for (size_t k = 0; k < p.size(); ++k)
            if (z(static_cast<Eigen::Index>(k)) <= 1e-12) passive[static_cast<size_t>(p[k])] = 0, kept_all = false;
        if (kept_all) {
            for (size_t k = 0; k < p.size(); ++k) x(p[k]) = z(static_cast<Eigen::Index>(k));
            return;
        }
    }
}

// Lawson-Hanson's outer loop on the row-scaled problem: `as` (dense or sparse), `bs`; each
// passive-set system (As_P' As_P + ridge) z = As_P' bs - penalty/2 is solved by `solve_passive`.
template <class Matrix, class SolvePassive>
NnlsResult active_set(const Matrix& as, const Eigen::VectorXd& bs, const Eigen::VectorXd& atb, double penalty,
                      const NnlsOptions& options, const std::vector<char>& start, const ColumnRows* rows,
                      SolvePassive&& solve_passive) {
    const Eigen::Index n = as.cols();
    NnlsResult result;
    result.x = Eigen::VectorXd::Zero(n);
    const double half_penalty = 0.5 * penalty;
    const double tol = 1e-10 * std::max(1.0, atb.cwiseAbs().maxCoeff());
    const int max_iterations = options.max_iterations > 0 ? options.max_iterations : static_cast<int>(3 * n + 10);
    std::vector<char> passive(n, 0);
    std::vector<char> blocked(n, 0);  // just added and immediately dropped: skip until x moves
    Eigen::VectorXd& x = result.x;
    if (static_cast<Eigen::Index>(start.size()) == n) {
        passive = start;
        warm_start(x, passive, solve_passive);
    }
    Eigen::VectorXd residual = bs - as * x;
    for (result.iterations = 0; result.iterations < max_iterations; ++result.iterations) {
        // Dual: minus half the gradient of the objective.
        Eigen::VectorXd dual = as.transpose() * residual;
        dual.array() -= half_penalty;
        std::vector<Eigen::Index> entering = entering_variables(dual, passive, blocked, tol, rows, as.rows());
        if (entering.empty()) {
            result.converged = true;
            break;
        }
        for (Eigen::Index j : entering) passive[j] = 1;
        bool moved = inner_loop(x, passive, entering.front(), solve_passive);
        residual = bs - as * x;
        if (moved) std::fill(blocked.begin(), blocked.end(), 0);
        for (Eigen::Index j : entering)
            if (!passive[j] && x(j) == 0 && !moved) blocked[j] = 1;
    }
    return result;
}

// The right-hand side of a passive-set system.
Eigen::VectorXd passive_rhs(const Eigen::VectorXd& atb, const std::vector<Eigen::Index>& p, double half_penalty) {
    Eigen::VectorXd rhs(static_cast<Eigen::Index>(p.size()));
    for (size_t k = 0; k < p.size(); ++k) rhs(static_cast<Eigen::Index>(k)) = atb(p[k]) - half_penalty;
    return rhs;
}

// Up to kDenseColumns routes (every field corridor so far: Chattanooga has 732 candidates): dense
// matrices, As' As formed once, each passive system taken from its rows and columns.
NnlsResult nnls_dense(const Eigen::SparseMatrix<double>& scaled, const Eigen::VectorXd& bs, double penalty,
                      const NnlsOptions& options, const std::vector<char>& start, const ColumnRows* rows) {
    const Eigen::MatrixXd as(scaled);
    const Eigen::VectorXd atb = as.transpose() * bs;
    const Eigen::MatrixXd gram_all = as.transpose() * as;
    auto solve_passive = [&](const std::vector<Eigen::Index>& p) {
        const auto np = static_cast<Eigen::Index>(p.size());
        Eigen::MatrixXd gram(np, np);
        for (Eigen::Index c = 0; c < np; ++c)
            for (Eigen::Index r = 0; r < np; ++r)
                gram(r, c) = gram_all(p[static_cast<size_t>(r)], p[static_cast<size_t>(c)]);
        double scale = gram.rows() > 0 ? std::max(gram.diagonal().mean(), 1e-300) : 1.0;
        gram.diagonal().array() += options.ridge * scale;
        return Eigen::VectorXd(gram.ldlt().solve(passive_rhs(atb, p, 0.5 * penalty)));
    };
    return active_set(as, bs, atb, penalty, options, start, rows, solve_passive);
}

// More routes (a long corridor, a grid): the incidence is sparse (a route makes a few movements),
// and so are the passive systems As_P' As_P. They are formed from the passive columns alone: the
// dense As' As grew as routes^2 x movements (a 48-signal corridor with a day of counts: 166 of
// its 169 s), and even the sparse one, formed for every interval, cost more than the few
// passive-set solves a warm start leaves.
NnlsResult nnls_sparse(const Eigen::SparseMatrix<double>& as, const Eigen::VectorXd& bs, double penalty,
                       const NnlsOptions& options, const std::vector<char>& start, const ColumnRows* rows) {
    const Eigen::VectorXd atb = as.transpose() * bs;
    auto solve_passive = [&](const std::vector<Eigen::Index>& p) {
        const auto np = static_cast<Eigen::Index>(p.size());
        Eigen::SparseMatrix<double> columns(as.rows(), np);
        Eigen::Index nonzeros = 0;
        for (Eigen::Index j : p) nonzeros += as.col(j).nonZeros();
        columns.reserve(nonzeros);
        for (Eigen::Index c = 0; c < np; ++c) {
            columns.startVec(c);
            for (Eigen::SparseMatrix<double>::InnerIterator it(as, p[static_cast<size_t>(c)]); it; ++it)
                columns.insertBack(it.row(), c) = it.value();
        }
        columns.finalize();
        Eigen::SparseMatrix<double> gram = Eigen::SparseMatrix<double>(columns.transpose()) * columns;
        double trace = 0;
        for (Eigen::Index k = 0; k < np; ++k) trace += gram.coeff(k, k);
        double scale = np > 0 ? std::max(trace / static_cast<double>(np), 1e-300) : 1.0;
        Eigen::SparseMatrix<double> ridge(np, np);
        ridge.setIdentity();
        gram += ridge * (options.ridge * scale);
        Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> factor(gram);
        return Eigen::VectorXd(factor.solve(passive_rhs(atb, p, 0.5 * penalty)));
    };
    return active_set(as, bs, atb, penalty, options, start, rows, solve_passive);
}

}  // namespace

NnlsResult nnls(const Eigen::MatrixXd& a, const Eigen::VectorXd& b, const Eigen::VectorXd& w, double penalty,
                const NnlsOptions& options, const std::vector<char>& start) {
    return nnls(Eigen::SparseMatrix<double>(a.sparseView()), b, w, penalty, options, start);
}

NnlsResult nnls(const Eigen::SparseMatrix<double>& a, const Eigen::VectorXd& b, const Eigen::VectorXd& w,
                double penalty, const NnlsOptions& options, const std::vector<char>& start) {
    if (a.cols() == 0) {
        NnlsResult empty;
        empty.converged = true;
        return empty;
    }
    // Scale rows by sqrt(w) so the weighted problem is an ordinary one; both paths and the
    // batches' movement lists start from the same scaled matrix.
    const Eigen::VectorXd sw = w.cwiseMax(0).cwiseSqrt();
    const Eigen::VectorXd bs = sw.cwiseProduct(b);
    const Eigen::SparseMatrix<double> scaled = Eigen::SparseMatrix<double>(sw.asDiagonal() * a).pruned();
    const ColumnRows rows = options.batch_entering ? column_rows(scaled) : ColumnRows{};
    const ColumnRows* batch = options.batch_entering ? &rows : nullptr;
    return a.cols() <= kDenseColumns ? nnls_dense(scaled, bs, penalty, options, start, batch)
                                     : nnls_sparse(scaled, bs, penalty, options, start, batch);
}

Eigen::MatrixXd geh_weights(const Eigen::MatrixXd& targets) {
    Eigen::MatrixXd w(targets.rows(), targets.cols());
    for (Eigen::Index i = 0; i < targets.rows(); ++i)
        for (Eigen::Index k = 0; k < targets.cols(); ++k)
            w(i, k) = std::isnan(targets(i, k)) ? 0.0 : 1.0 / std::max(targets(i, k), 1.0);
    return w;
}

namespace {

// Share of the vehicles entering uniformly during interval k that reach a point `delay`
// seconds downstream during interval j.
double overlap_share(const std::vector<counts::Interval>& iv, size_t k, size_t j, double delay) {
    double b = iv[k].begin + delay, e = iv[k].end + delay;
    double lo = std::max(b, iv[j].begin), hi = std::min(e, iv[j].end);
    return hi > lo ? (hi - lo) / (e - b) : 0.0;
}

double delay_of(const FitProblem& p, Eigen::Index row, Eigen::Index route) {
    return p.delay.size() == 0 ? 0.0 : p.delay(row, route);
}

}  // namespace

FitProblem make_problem(const net::Network& net, const CandidateSet& candidates,
                        const std::vector<counts::Interval>& intervals, bool travel_time_shift) {
    FitProblem p;
    p.routes = candidates.routes;
    p.intervals = intervals;
    std::sort(p.intervals.begin(), p.intervals.end());
    for (const auto& mp : candidates.movement_paths) p.rows.push_back(mp.row);
    const auto n_rows = static_cast<Eigen::Index>(p.rows.size());
    const auto n_routes = static_cast<Eigen::Index>(p.routes.size());
    std::vector<Eigen::Index> equation_of;
    for (size_t i = 0; i < p.rows.size(); ++i) {
        if (equation_of.size() <= p.rows[i]) equation_of.resize(p.rows[i] + 1, -1);
        equation_of[p.rows[i]] = static_cast<Eigen::Index>(i);
    }
    p.incidence = Eigen::MatrixXd::Zero(n_rows, n_routes);
    if (travel_time_shift) p.delay = Eigen::MatrixXd::Zero(n_rows, n_routes);
    auto carried = route_movements(p.routes, candidates.movement_paths);
    for (Eigen::Index r = 0; r < n_routes; ++r) {
        for (size_t row : carried[r]) {
            Eigen::Index i = equation_of[row];
            p.incidence(i, r) = 1.0;
            if (!travel_time_shift) continue;
            // Free-flow time up to the end of the movement's approach edge (where it is counted).
            const auto& from = candidates.movement_paths[i].edges.front();
            double t = 0;
            for (const auto& id : p.routes[r].edges) {
                const net::Edge* e = net.find_edge(id);
                if (e && e->speed() > 0) t += e->length() / e->speed();
                if (id == from) break;
            }
            p.delay(i, r) = t;
        }
    }
    return p;
}

Eigen::MatrixXd movement_flows(const FitProblem& p, const Eigen::MatrixXd& flows) {
    const auto n_iv = static_cast<Eigen::Index>(p.intervals.size());
    if (p.delay.size() == 0) return p.incidence * flows;
    Eigen::MatrixXd out = Eigen::MatrixXd::Zero(p.incidence.rows(), n_iv);
    for (Eigen::Index i = 0; i < p.incidence.rows(); ++i)
        for (Eigen::Index r = 0; r < p.incidence.cols(); ++r) {
            if (p.incidence(i, r) == 0) continue;
            for (Eigen::Index k = 0; k < n_iv; ++k) {
                if (flows(r, k) == 0) continue;
                for (Eigen::Index j = k; j < n_iv; ++j)
                    out(i, j) += flows(r, k) * overlap_share(p.intervals, k, j, delay_of(p, i, r));
            }
        }
    return out;
}

FitSolution solve(const FitProblem& p, const Eigen::MatrixXd& targets, const Eigen::MatrixXd& weights,
                  const FitOptions& options) {
    const auto n_rows = p.incidence.rows(), n_routes = p.incidence.cols();
    const auto n_iv = static_cast<Eigen::Index>(p.intervals.size());
    FitSolution s;
    s.flows = Eigen::MatrixXd::Zero(n_routes, n_iv);
    // Only routes that make at least one movement can be fitted; the others stay at zero. Each
    // route's movements (its incidence column's nonzeros) are listed once: the matrices below
    // are rows x routes, but a route makes a few movements.
    std::vector<Eigen::Index> used;
    std::vector<std::vector<Eigen::Index>> rows_of;  // per used route
    for (Eigen::Index r = 0; r < n_routes; ++r) {
        std::vector<Eigen::Index> rows;
        for (Eigen::Index i = 0; i < n_rows; ++i)
            if (p.incidence(i, r) != 0) rows.push_back(i);
        if (rows.empty()) continue;
        used.push_back(r);
        rows_of.push_back(std::move(rows));
    }
    Eigen::MatrixXd carry = Eigen::MatrixXd::Zero(n_rows, n_iv);  // arrivals from earlier intervals
    // The routes in use in one interval start the next one's search: field counts differ little
    // from one interval to the next (Chattanooga's day: 1,372 outer iterations instead of 10,067).
    std::vector<char> in_use;
    if (options.warm_start) in_use.assign(used.size(), 0);
    for (Eigen::Index k = 0; k < n_iv; ++k) {
        // Built from the nonzeros alone: a dense rows x routes matrix per interval grew as the
        // square of a corridor's length.
        std::vector<Eigen::Triplet<double>> entries;
        for (size_t c = 0; c < used.size(); ++c)
            for (Eigen::Index i : rows_of[c])
                entries.emplace_back(
                    i, static_cast<Eigen::Index>(c),
                    p.incidence(i, used[c]) * overlap_share(p.intervals, static_cast<size_t>(k), static_cast<size_t>(k),
                                                            delay_of(p, i, used[c])));
        Eigen::SparseMatrix<double> a(n_rows, static_cast<Eigen::Index>(used.size()));
        a.setFromTriplets(entries.begin(), entries.end());
        Eigen::VectorXd b(n_rows), w(n_rows);
        for (Eigen::Index i = 0; i < n_rows; ++i) {
            bool counted = !std::isnan(targets(i, k));
            b(i) = counted ? targets(i, k) - carry(i, k) : 0.0;
            w(i) = counted ? weights(i, k) : 0.0;
        }
        auto r = nnls(a, b, w, options.penalty, options.nnls, in_use);
        s.iterations += r.iterations;
        s.converged = s.converged && r.converged;
        for (size_t c = 0; c < used.size(); ++c) {
            s.flows(used[c], k) = r.x(static_cast<Eigen::Index>(c));
            if (options.warm_start) in_use[c] = r.x(static_cast<Eigen::Index>(c)) > 0;
        }
        if (p.delay.size() != 0)
            for (size_t c = 0; c < used.size(); ++c) {
                double x = r.x(static_cast<Eigen::Index>(c));
                if (x == 0) continue;
                for (Eigen::Index i : rows_of[c])
                    for (Eigen::Index j = k + 1; j < n_iv; ++j)
                        carry(i, j) += x * overlap_share(p.intervals, static_cast<size_t>(k), static_cast<size_t>(j),
                                                         delay_of(p, i, used[c]));
            }
    }
    s.fitted = movement_flows(p, s.flows);
    return s;
}

}  // namespace crossroads::demand
