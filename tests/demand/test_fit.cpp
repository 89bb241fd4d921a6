#include "demand/fit.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace crossroads::demand;

namespace {

double objective(const Eigen::MatrixXd& a, const Eigen::VectorXd& b, const Eigen::VectorXd& w, double penalty,
                 const Eigen::VectorXd& x) {
    Eigen::VectorXd r = a * x - b;
    return (w.array() * r.array().square()).sum() + penalty * x.sum();
}

// Exhaustive reference: for every subset of free variables solve the (penalised) normal
// equations and keep the best non-negative solution.
Eigen::VectorXd brute_force(const Eigen::MatrixXd& a, const Eigen::VectorXd& b, const Eigen::VectorXd& w,
                            double penalty) {
    const int n = static_cast<int>(a.cols());
    Eigen::VectorXd best = Eigen::VectorXd::Zero(n);
    double best_value = objective(a, b, w, penalty, best);
    for (int mask = 1; mask < (1 << n); ++mask) {
        std::vector<int> p;
        for (int j = 0; j < n; ++j)
            if (mask & (1 << j)) p.push_back(j);
        Eigen::MatrixXd ap(a.rows(), static_cast<Eigen::Index>(p.size()));
        for (size_t k = 0; k < p.size(); ++k) ap.col(static_cast<Eigen::Index>(k)) = a.col(p[k]);
        Eigen::MatrixXd g = ap.transpose() * w.asDiagonal() * ap;
        Eigen::VectorXd rhs = ap.transpose() * w.asDiagonal() * b;
        rhs.array() -= penalty / 2;
        Eigen::VectorXd z = g.completeOrthogonalDecomposition().solve(rhs);
        if ((z.array() < 0).any()) continue;
        Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
        for (size_t k = 0; k < p.size(); ++k) x(p[k]) = z(static_cast<Eigen::Index>(k));
        double v = objective(a, b, w, penalty, x);
        if (v < best_value) {
            best_value = v;
            best = x;
        }
    }
    return best;
}

// A corridor's incidence: each route makes 2-6 consecutive movements from a random first one.
Eigen::MatrixXd random_corridor(std::mt19937& rng, int rows, int cols) {
    Eigen::MatrixXd a = Eigen::MatrixXd::Zero(rows, cols);
    std::uniform_int_distribution<int> first(0, rows - 6), span(2, 6);
    for (int c = 0; c < cols; ++c) {
        int from = first(rng), length = span(rng);
        for (int r = from; r < from + length; ++r) a(r, c) = 1;
    }
    return a;
}

// A long corridor's problem: 1,200 routes among 240 movements (more routes than the dense
// solver takes: fit.cpp, kDenseColumns), every `stride`-th route carrying 0-40 vehicles, and the
// movement totals they give (`b`, for the test to perturb).
struct CorridorProblem {
    Eigen::MatrixXd a;
    Eigen::VectorXd b;
    Eigen::VectorXd w;
};

CorridorProblem corridor_problem(std::mt19937& rng, int stride) {
    const int rows = 240, cols = 1200;
    CorridorProblem p{random_corridor(rng, rows, cols), {}, Eigen::VectorXd::Ones(rows)};
    Eigen::VectorXd truth = Eigen::VectorXd::Zero(cols);
    std::uniform_real_distribution<double> flow(0, 40);
    for (int c = 0; c < cols; c += stride) truth(c) = flow(rng);
    p.b = p.a * truth;
    return p;
}

}  // namespace

TEST(Nnls, ReturnsTheExactSolutionWhenItIsNonNegative) {
    Eigen::MatrixXd a(3, 3);
    a << 1, 0, 1, 0, 1, 1, 1, 1, 0;
    Eigen::VectorXd x_true(3);
    x_true << 3, 5, 7;
    Eigen::VectorXd b = a * x_true;
    auto r = nnls(a, b, Eigen::VectorXd::Ones(3), 0.0);
    ASSERT_TRUE(r.converged);
    for (int j = 0; j < 3; ++j) EXPECT_NEAR(r.x(j), x_true(j), 1e-6);
}

TEST(Nnls, ClampsAtZeroWhereLeastSquaresGoesNegative) {
    // min (x1-2)^2 + (x2+1)^2 + (x1+x2-1)^2, x >= 0: by hand x = (1.5, 0).
    Eigen::MatrixXd a(3, 2);
    a << 1, 0, 0, 1, 1, 1;
    Eigen::VectorXd b(3);
    b << 2, -1, 1;
    auto r = nnls(a, b, Eigen::VectorXd::Ones(3), 0.0);
    ASSERT_TRUE(r.converged);
    EXPECT_NEAR(r.x(0), 1.5, 1e-6);  // the ridge term moves it by ~1e-9
    EXPECT_NEAR(r.x(1), 0.0, 1e-12);
}

TEST(Nnls, MatchesExhaustiveSearchOnRandomProblems) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-1, 1);
    for (int trial = 0; trial < 40; ++trial) {
        Eigen::MatrixXd a(6, 5);
        for (Eigen::Index i = 0; i < a.size(); ++i) a.data()[i] = u(rng);
        Eigen::VectorXd b(6), w(6);
        for (int i = 0; i < 6; ++i) {
            b(i) = 3 * u(rng);
            w(i) = 0.2 + std::abs(u(rng));
        }
        double penalty = trial % 2 ? 0.1 : 0.0;
        Eigen::VectorXd ref = brute_force(a, b, w, penalty);
        NnlsOptions one_at_a_time;
        one_at_a_time.batch_entering = false;
        for (const NnlsOptions& options : {NnlsOptions{}, one_at_a_time}) {
            auto r = nnls(a, b, w, penalty, options);
            ASSERT_TRUE(r.converged) << "trial " << trial;
            EXPECT_NEAR(objective(a, b, w, penalty, r.x), objective(a, b, w, penalty, ref), 1e-7)
                << "trial " << trial << (options.batch_entering ? "" : ", one at a time");
            EXPECT_GE(r.x.minCoeff(), 0.0);
        }
    }
}

// A long corridor's problem (the sparse solver runs): its answer must meet the optimality
// conditions (KKT): x >= 0, zero gradient where x > 0, none pointing down where x = 0.
TEST(Nnls, ALongCorridorsProblemMeetsTheOptimalityConditions) {
    std::mt19937 rng(7);
    auto [a, b, w] = corridor_problem(rng, 2);
    const auto rows = a.rows(), cols = a.cols();
    std::uniform_real_distribution<double> flow(0, 40);
    for (Eigen::Index r = 0; r < rows; ++r) b(r) += flow(rng) - 20;  // counts that no flows give exactly
    b = b.cwiseMax(0);
    const double penalty = 0.1;
    auto result = nnls(a, b, w, penalty);
    ASSERT_TRUE(result.converged);
    int positive = 0;
    Eigen::VectorXd gradient = 2 * a.transpose() * (w.asDiagonal() * (a * result.x - b));
    gradient.array() += penalty;
    for (int c = 0; c < cols; ++c) {
        ASSERT_GE(result.x(c), 0);
        if (result.x(c) > 1e-9) {
            ++positive;
            EXPECT_NEAR(gradient(c), 0, 1e-5) << c;
        } else {
            EXPECT_GT(gradient(c), -1e-5) << c;
        }
    }
    EXPECT_GT(positive, 100);
}

// The next interval of the same corridor (the counts moved a little): started from the first
// interval's positive variables, the search reaches the same optimum in far fewer iterations,
// and a start with wrong guesses (every other variable, half of them zero at the optimum) still
// ends at it.
TEST(Nnls, AWarmStartReachesTheSameOptimumInFewerIterations) {
    std::mt19937 rng(11);
    auto [a, b1, w] = corridor_problem(rng, 3);
    const auto rows = a.rows(), cols = a.cols();
    std::uniform_real_distribution<double> noise(-5, 5);
    Eigen::VectorXd b2 = b1;
    for (Eigen::Index r = 0; r < rows; ++r) b2(r) = std::max(0.0, b2(r) + noise(rng));
    const double penalty = 0.1;
    auto first_interval = nnls(a, b1, w, penalty);
    ASSERT_TRUE(first_interval.converged);
    std::vector<char> in_use(cols), every_other(cols);
    for (int c = 0; c < cols; ++c) in_use[c] = first_interval.x(c) > 0, every_other[c] = c % 2 == 0;
    auto cold = nnls(a, b2, w, penalty);
    auto warm = nnls(a, b2, w, penalty, {}, in_use);
    auto guessed = nnls(a, b2, w, penalty, {}, every_other);
    ASSERT_TRUE(cold.converged && warm.converged && guessed.converged);
    double best = objective(a, b2, w, penalty, cold.x);
    EXPECT_NEAR(objective(a, b2, w, penalty, warm.x), best, 1e-6 * best);
    EXPECT_NEAR(objective(a, b2, w, penalty, guessed.x), best, 1e-6 * best);
    EXPECT_GE(warm.x.minCoeff(), 0);
    EXPECT_GE(guessed.x.minCoeff(), 0);
    EXPECT_LT(warm.iterations * 4, cold.iterations) << warm.iterations << " against " << cold.iterations;
}

// The same corridor's problem solved letting every route whose movements no stronger one makes
// enter at once (the default), and one route at a time as Lawson-Hanson does: the same optimum,
// in a fraction of the iterations.
TEST(Nnls, EnteringInBatchesReachesTheSameOptimumInFewerIterations) {
    std::mt19937 rng(5);
    auto [a, b, w] = corridor_problem(rng, 3);
    std::uniform_real_distribution<double> noise(-5, 5);
    for (Eigen::Index r = 0; r < a.rows(); ++r) b(r) = std::max(0.0, b(r) + noise(rng));
    const double penalty = 0.1;
    NnlsOptions one_at_a_time;
    one_at_a_time.batch_entering = false;
    auto single = nnls(a, b, w, penalty, one_at_a_time);
    auto batched = nnls(a, b, w, penalty);
    ASSERT_TRUE(single.converged && batched.converged);
    double best = objective(a, b, w, penalty, single.x);
    EXPECT_NEAR(objective(a, b, w, penalty, batched.x), best, 1e-6 * best);
    EXPECT_GE(batched.x.minCoeff(), 0);
    EXPECT_LT(batched.iterations * 4, single.iterations) << batched.iterations << " against " << single.iterations;
}

TEST(Nnls, PenaltyPrefersOneLongTripOverTwoShortOnes) {
    // Columns: a long route making movements 1 and 2, and two short routes making one each.
    // Without the price per vehicle all splits fit exactly; with it the long route wins.
    Eigen::MatrixXd a(2, 3);
    a << 1, 1, 0, 1, 0, 1;
    Eigen::VectorXd b(2);
    b << 100, 100;
    Eigen::VectorXd w = b.cwiseInverse();
    auto r = nnls(a, b, w, 1e-3);
    ASSERT_TRUE(r.converged);
    EXPECT_NEAR(r.x(0), 100, 0.1);
    EXPECT_NEAR(r.x(1), 0, 1e-6);
    EXPECT_NEAR(r.x(2), 0, 1e-6);
}

TEST(Nnls, IdenticalColumnsDoNotBreakIt) {
    Eigen::MatrixXd a(2, 3);
    a << 1, 1, 0, 0, 0, 1;
    Eigen::VectorXd b(2);
    b << 40, 10;
    auto r = nnls(a, b, Eigen::VectorXd::Ones(2), 1e-3);
    ASSERT_TRUE(r.converged);
    EXPECT_NEAR(r.x(0) + r.x(1), 40, 0.01);
    EXPECT_NEAR(r.x(2), 10, 0.01);
}

TEST(Fit, SolvesEachIntervalAndSkipsUncountedCells) {
    FitProblem p;
    p.routes = {{"r0", {"a", "b"}}, {"r1", {"c", "d"}}};
    p.rows = {0, 1};
    p.incidence = Eigen::MatrixXd::Identity(2, 2);
    p.intervals = {{0, 900}, {900, 1800}};
    Eigen::MatrixXd t(2, 2);
    t << 10, 20, 30, std::nan("");
    auto s = solve(p, t, geh_weights(t));
    // The price per vehicle (1e-3) leaves each flow short by penalty * c / 2 = 0.05% of it.
    EXPECT_NEAR(s.flows(0, 0), 10, 0.006);
    EXPECT_NEAR(s.flows(0, 1), 20, 0.011);
    EXPECT_NEAR(s.flows(1, 0), 30, 0.016);
    EXPECT_NEAR(s.flows(1, 1), 0, 1e-9);  // nothing asks for it: the price keeps it at zero
    EXPECT_EQ(geh_weights(t)(1, 1), 0.0);
    EXPECT_NEAR(geh_weights(t)(0, 0), 0.1, 1e-12);
}

TEST(Fit, TravelTimeShiftCreditsLaterIntervals) {
    // One route, one movement reached 300 s after entering, two 900 s intervals. Entering
    // uniformly, a third of interval 0's vehicles are counted in interval 1.
    FitProblem p;
    p.routes = {{"r0", {"a", "b"}}};
    p.rows = {0};
    p.incidence = Eigen::MatrixXd::Ones(1, 1);
    p.delay = Eigen::MatrixXd::Constant(1, 1, 300.0);
    p.intervals = {{0, 900}, {900, 1800}};
    Eigen::MatrixXd t(1, 2);
    t << 60, 90;
    auto s = solve(p, t, geh_weights(t), FitOptions{0.0, {}});
    EXPECT_NEAR(s.flows(0, 0), 90, 1e-6);               // 2/3 of 90 = 60 in interval 0
    EXPECT_NEAR(s.flows(0, 1), (90 - 30) * 1.5, 1e-6);  // 30 carried over; 2/3 of x1 = 60
    EXPECT_NEAR(s.fitted(0, 0), 60, 1e-6);
    EXPECT_NEAR(s.fitted(0, 1), 90, 1e-6);
}
