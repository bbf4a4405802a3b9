// The Ouyang–Shang kernel's searches without data-dependent jumps (the pivot search of eliminate()
// and the pair search of the projection) against the plain loops they replace: a scan that keeps
// the first strictly larger entry and a pair loop that skips parallel strips and keeps the first
// strictly larger bound. They must choose the same pivot and the same pair and compute the same
// numbers, bit for bit, on random problems and on degenerate ones built to tie (entries of equal
// size, parallel and repeated strips, zero rows, one huge limit), so every status and tension of
// the kernel is what the plain loops gave.
#include "problems.hpp"
#include "taut/batch.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <random>
#include <vector>

namespace {

using namespace taut;
using namespace taut_test;

// The plain complete-pivoting elimination, written as before the kernel work: the reference.
bool reference_eliminate(const StructureMatrix& A, const Wrench& w, Tableau& t, double* smallest_pivot,
                         double rank_tolerance) {
    const int n = static_cast<int>(A.rows()), m = static_cast<int>(A.cols());
    t.n = n;
    t.m = m;
    if (m < n) return false;
    double L[kMaxDof][kMaxCables + 1];
    int cable[kMaxCables];
    double a_max = 0.0;
    for (int i = 0; i < n; ++i) {
        for (int j = 0; j < m; ++j) {
            L[i][j] = A(i, j);
            a_max = max_of(a_max, std::fabs(L[i][j]));
        }
        L[i][m] = w[i];
    }
    for (int j = 0; j < m; ++j) cable[j] = j;
    if (!(a_max > 0.0)) return false;
    const double threshold = rank_tolerance * a_max;
    for (int k = 0; k < n; ++k) {
        int best_row = k, best_col = k;
        double best = -1.0;
        for (int i = k; i < n; ++i)
            for (int c = k; c < m; ++c) {
                const double v = std::fabs(L[i][c]);
                if (v > best) { best = v; best_row = i; best_col = c; }
            }
        if (!(best > threshold)) return false;
        *smallest_pivot = k == 0 ? best : min_of(*smallest_pivot, best);
        if (best_row != k)
            for (int c = 0; c <= m; ++c) std::swap(L[k][c], L[best_row][c]);
        if (best_col != k) {
            for (int i = 0; i < n; ++i) std::swap(L[i][k], L[i][best_col]);
            std::swap(cable[k], cable[best_col]);
        }
        const double inv_pivot = 1.0 / L[k][k];
        for (int i = k + 1; i < n; ++i) {
            const double f = L[i][k] * inv_pivot;
            if (f == 0.0) continue;
            for (int c = k + 1; c <= m; ++c) L[i][c] -= f * L[k][c];
        }
    }
    *smallest_pivot /= a_max;
    for (int i = n - 1; i >= 0; --i) {
        const double inv_pivot = 1.0 / L[i][i];
        for (int c = n; c <= m; ++c) {
            double v = L[i][c];
            for (int l = i + 1; l < n; ++l) v -= L[i][l] * L[l][c];
            L[i][c] = v * inv_pivot;
        }
    }
    for (int i = 0; i < n; ++i) {
        for (int c = n; c < m; ++c) t.M[i][cable[c]] = L[i][c];
        t.M[i][m] = L[i][m];
        t.basic_of_row[i] = cable[i];
    }
    for (int c = 0; c < m; ++c) t.row_of[cable[c]] = c < n ? c : -1;
    return true;
}

// The plain pair loop of the projection, widened by widen·τ: the reference.
ouyang_shang::Extreme reference_project(const ouyang_shang::Reduced& red, double dx, double dy, double widen) {
    ouyang_shang::Extreme e;
    const int m = red.m;
    const double low = widen * red.tol_low;
    for (int i = 0; i < m; ++i) {
        const double ai = red.a[i], bi = red.b[i];
        const double ni = std::fabs(ai) + std::fabs(bi);
        const double hi_i = red.hi[i] + widen * red.tol_hi[i], lo_i = red.lo[i] - low;
        for (int j = i + 1; j < m; ++j) {
            const double aj = red.a[j], bj = red.b[j];
            const double D = ai * bj - bi * aj;
            if (!(std::fabs(D) > ouyang_shang::kParallelTolerance * ni * (std::fabs(aj) + std::fabs(bj)))) continue;
            const double inv_D = 1.0 / D;
            const double alpha = (dy * aj - dx * bj) * inv_D;
            const double beta = (dx * bi - dy * ai) * inv_D;
            const double si = alpha >= 0.0 ? hi_i : lo_i;
            const double sj = beta >= 0.0 ? red.hi[j] + widen * red.tol_hi[j] : red.lo[j] - low;
            const double bound = -(alpha * si + beta * sj);
            if (bound > e.value) {
                e.value = bound;
                e.strip[0] = i; e.strip[1] = j;
                e.upper[0] = alpha >= 0.0; e.upper[1] = beta >= 0.0;
                e.weight[0] = std::fabs(alpha); e.weight[1] = std::fabs(beta);
                e.x = (si * bj - bi * sj) * inv_D;
                e.y = (ai * sj - si * aj) * inv_D;
            }
        }
    }
    return e;
}

// any_zero: a value of 0 may have either sign (project_y_range()'s opposite direction).
void expect_same_extreme(const ouyang_shang::Extreme& got, const ouyang_shang::Extreme& want, int trial,
                         bool any_zero = false) {
    const bool zeros = any_zero && got.value == 0.0 && want.value == 0.0;
    EXPECT_TRUE(zeros || same_bits(got.value, want.value)) << "trial " << trial << ": " << got.value << " vs " << want.value;
    for (int k = 0; k < 2; ++k) {
        EXPECT_EQ(got.strip[k], want.strip[k]) << "trial " << trial;
        if (want.strip[0] < 0) continue;
        EXPECT_EQ(got.upper[k], want.upper[k]) << "trial " << trial;
        EXPECT_TRUE(same_bits(got.weight[k], want.weight[k])) << "trial " << trial;
    }
    if (want.strip[0] < 0) return;
    EXPECT_TRUE(same_bits(got.x, want.x)) << "trial " << trial;
    EXPECT_TRUE(same_bits(got.y, want.y)) << "trial " << trial;
}

// Entries that tie: small integers (|A| equal in many places), zeros, a repeated column.
StructureMatrix tying_matrix(std::mt19937& rng, int n, int m) {
    std::uniform_int_distribution<int> entry(-2, 2);
    StructureMatrix A(n, m);
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < m; ++j) A(i, j) = entry(rng);
    if (rng() % 3 == 0) A.col(m - 1) = A.col(0);
    if (rng() % 5 == 0) A.row(n - 1).setZero();
    return A;
}

StructureMatrix random_matrix(std::mt19937& rng, int n, int m) {
    std::normal_distribution<double> normal;
    StructureMatrix A(n, m);
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < m; ++j) A(i, j) = normal(rng);
    return A;
}

const int kSizes[][2] = {{6, 8}, {3, 5}, {2, 4}, {4, 6}, {6, 10}, {6, 6}, {3, 3}};

TEST(KernelAgreement, EliminationChoosesThePivotsOfThePlainScan) {
    std::mt19937 rng(12);
    std::normal_distribution<double> normal;
    int compared = 0, deficient = 0;
    for (int trial = 0; trial < 6000; ++trial) {
        const int* size = kSizes[trial % 7];
        const int n = size[0], m = size[1];
        const StructureMatrix A = trial % 2 ? tying_matrix(rng, n, m) : random_matrix(rng, n, m);
        Wrench w(n);
        for (int i = 0; i < n; ++i) w[i] = 100.0 * normal(rng);
        Tableau got, want;
        double got_pivot = NAN, want_pivot = NAN;
        const bool ok = eliminate(A, w, got, nullptr, &got_pivot, kRankTolerance);
        ASSERT_EQ(ok, reference_eliminate(A, w, want, &want_pivot, kRankTolerance)) << "trial " << trial;
        if (!ok) { ++deficient; continue; }
        ++compared;
        EXPECT_TRUE(same_bits(got_pivot, want_pivot)) << "trial " << trial;
        for (int i = 0; i < n; ++i) {
            ASSERT_EQ(got.basic_of_row[i], want.basic_of_row[i]) << "trial " << trial << " row " << i;
            EXPECT_TRUE(same_bits(got.rhs(i), want.rhs(i))) << "trial " << trial;
            for (int j = 0; j < m; ++j)
                if (!want.is_basic(j)) EXPECT_TRUE(same_bits(got.M[i][j], want.M[i][j])) << "trial " << trial;
        }
        for (int j = 0; j < m; ++j) EXPECT_EQ(got.row_of[j], want.row_of[j]) << "trial " << trial;
    }
    EXPECT_GT(compared, 4000);
    EXPECT_GT(deficient, 50);  // the tying family reaches the rank test too
}

// The factors eliminate() keeps (BasisFactors) solve Bᵀ·y = v on its basis as a factorisation of B
// of its own does (solve_transposed), to rounding: complete pivoting and given columns, random and
// tying matrices.
TEST(KernelAgreement, KeptFactorsSolveTheTransposedSystem) {
    std::mt19937 rng(21);
    std::normal_distribution<double> normal;
    int compared = 0;
    for (int trial = 0; trial < 3000; ++trial) {
        const int* size = kSizes[trial % 7];
        const int n = size[0], m = size[1];
        const StructureMatrix A = trial % 2 ? tying_matrix(rng, n, m) : random_matrix(rng, n, m);
        Wrench w(n);
        for (int i = 0; i < n; ++i) w[i] = normal(rng);
        int given[kMaxDof];
        for (int k = 0; k < n; ++k) given[k] = (k + trial) % m;  // distinct columns, another order
        Tableau t;
        Factors factors;
        if (!eliminate(A, w, t, trial % 3 == 0 ? given : nullptr, nullptr, kRankTolerance, &factors)) {
            EXPECT_FALSE(factors.valid) << "trial " << trial;
            continue;
        }
        ASSERT_TRUE(factors.valid);
        double mu[kMaxCables], v[kMaxDof], got[kMaxDof], want[kMaxDof];
        for (int j = 0; j < m; ++j) mu[j] = normal(rng);
        for (int k = 0; k < n; ++k) v[k] = mu[t.basic_of_row[k]];
        if (!solve_transposed(A, t.basic_of_row, v, want)) continue;
        factors.solve_transposed(mu, got);
        ++compared;
        double size_y = 0.0;
        for (int i = 0; i < n; ++i) size_y = max_of(size_y, std::fabs(want[i]));
        for (int i = 0; i < n; ++i)
            EXPECT_NEAR(got[i], want[i], 1e-9 * (1.0 + size_y)) << "trial " << trial << " entry " << i;
        for (int k = 0; k < n; ++k) {  // and y solves it: (Bᵀ y)_k = Σ_i A(i, b_k) y_i = v_k
            double r = -v[k], scale = std::fabs(v[k]);
            for (int i = 0; i < n; ++i) {
                r += A(i, t.basic_of_row[k]) * got[i];
                scale += std::fabs(A(i, t.basic_of_row[k]) * got[i]);
            }
            EXPECT_LE(std::fabs(r), 1e-12 * (1.0 + scale)) << "trial " << trial << " column " << k;
        }
    }
    EXPECT_GT(compared, 2000);
}

// A plane with strips built to tie: parallel and repeated normals, zero coefficients, equal sides,
// one huge upper limit.
ouyang_shang::Reduced tying_plane(std::mt19937& rng, int m) {
    std::uniform_int_distribution<int> small(-2, 2);
    ouyang_shang::Reduced red;
    red.m = m;
    for (int j = 0; j < m; ++j) {
        red.a[j] = small(rng);
        red.b[j] = small(rng);
        red.lo[j] = small(rng) - 3.0;
        red.hi[j] = red.lo[j] + (rng() % 4 == 0 ? 0.0 : 1.0 + (rng() % 3));
        red.tol_hi[j] = 1e-10 * max_of(1.0, std::fabs(red.hi[j]));
    }
    if (rng() % 4 == 0) red.hi[0] = 1e12;
    red.tol_low = 1e-10;
    return red;
}

ouyang_shang::Reduced random_plane(std::mt19937& rng, int m) {
    std::normal_distribution<double> normal;
    ouyang_shang::Reduced red;
    red.m = m;
    for (int j = 0; j < m; ++j) {
        red.a[j] = normal(rng);
        red.b[j] = normal(rng);
        red.lo[j] = 10.0 * normal(rng);
        red.hi[j] = red.lo[j] + 50.0 * std::fabs(normal(rng));
        red.tol_hi[j] = 1e-10 * max_of(1.0, std::fabs(red.hi[j]));
    }
    red.tol_low = 1e-10;
    return red;
}

TEST(KernelAgreement, ProjectionChoosesThePairOfThePlainLoop) {
    std::mt19937 rng(13);
    std::normal_distribution<double> normal;
    const double directions[][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}, {1, 1}, {1, -1}, {0, 0}};
    const int sizes[] = {8, 5, 4, 6, 10, 16, 2};
    for (int trial = 0; trial < 6000; ++trial) {
        const int m = sizes[trial % 7];
        const ouyang_shang::Reduced red = trial % 2 ? tying_plane(rng, m) : random_plane(rng, m);
        for (const auto& d : directions) {
            expect_same_extreme(ouyang_shang::project(red, d[0], d[1]), reference_project(red, d[0], d[1], 0.0), trial);
            expect_same_extreme(ouyang_shang::project(red, d[0], d[1], 1.0), reference_project(red, d[0], d[1], 1.0), trial);
        }
        const double dx = normal(rng), dy = normal(rng);
        expect_same_extreme(ouyang_shang::project(red, dx, dy), reference_project(red, dx, dy, 0.0), trial);
        // The y-range of decide() and certificate(), both directions from one pass.
        for (double widen : {1.0, 0.5}) {
            ouyang_shang::Extreme bottom, top;
            ouyang_shang::project_y_range(red, widen, bottom, top);
            expect_same_extreme(bottom, reference_project(red, 0.0, 1.0, widen), trial, true);
            expect_same_extreme(top, reference_project(red, 0.0, -1.0, widen), trial, true);
        }
    }
}

// The reduction of the paper's grid and of random robots goes through both searches: the kernel's
// tableau is the plain scan's, so every pose gets the free cables and the plane it had before.
TEST(KernelAgreement, PaperGridReducesAsThePlainScan) {
    Wrench w(6);
    w << 5.0, 5.5, 5.0, 0.5, 0.4, 0.5;
    int poses = 0;
    for (int a = 0; a <= 20; a += 2)
        for (int b = 0; b <= 20; b += 2)
            for (int c = 0; c <= 20; c += 2, ++poses) {
                const Problem p = paper_robot(0.4 + 0.01 * a, 0.4 + 0.01 * b, 0.4 + 0.01 * c, w);
                Tableau got, want;
                double got_pivot, want_pivot;
                ASSERT_TRUE(eliminate(p.A, p.w, got, nullptr, &got_pivot, kRankTolerance));
                ASSERT_TRUE(reference_eliminate(p.A, p.w, want, &want_pivot, kRankTolerance));
                for (int i = 0; i < 6; ++i) ASSERT_EQ(got.basic_of_row[i], want.basic_of_row[i]) << "pose " << poses;
                ouyang_shang::Reduced red;
                ASSERT_EQ(ouyang_shang::reduce(p, red), Status::OPTIMAL);
                expect_same_extreme(ouyang_shang::project(red, red.lambda[0], red.lambda[1]),
                                    reference_project(red, red.lambda[0], red.lambda[1], 0.0), poses);
            }
    EXPECT_EQ(poses, 11 * 11 * 11);
}

// solve_batch checks the shared limits once and each item's A and w: the same statuses as solve() item
// by item, INVALID_INPUT exactly where check_problem() fails; cold, its bits; warm, its optimum.
TEST(KernelAgreement, BatchChecksAsSolveDoes) {
    Wrench w(6);
    w << 5.0, 5.5, 5.0, 0.5, 0.4, 0.5;
    std::vector<Problem> items;
    for (int k = 0; k < 12; ++k) items.push_back(paper_robot(0.4 + 0.02 * k, 0.5, 0.6 - 0.015 * k, w));
    items[3].A(2, 5) = NAN;
    items[7].w[4] = INFINITY;
    items[9].w << 5000.0, 0.0, 0.0, 0.0, 0.0, 0.0;  // more than 8 cables of 540 N can pull: infeasible
    const int k = static_cast<int>(items.size());
    std::vector<double> A(48 * k), wrenches(6 * k), tensions(8 * k), objective(k), residual(k);
    for (int item = 0; item < k; ++item)
        for (int i = 0; i < 6; ++i) {
            wrenches[6 * item + i] = items[item].w[i];
            for (int j = 0; j < 8; ++j) A[48 * item + 8 * i + j] = items[item].A(i, j);
        }
    const Problem& first = items[0];
    for (const bool bad_limits : {false, true}) {
        Tensions t_max = first.t_max;
        if (bad_limits) t_max[6] = 0.5;  // below t_min
        for (const bool warm : {false, true}) {  // cold: solve()'s bits; warm: its statuses, its optimum
            std::vector<int> status(k);
            solve_batch(k, 6, 8, A.data(), wrenches.data(), 6, first.t_min.data(), t_max.data(), first.cost.data(),
                        Method::OUYANG_SHANG, 2, BatchOutput{status.data(), tensions.data(), objective.data(), residual.data()},
                        Settings(), warm);
            for (int item = 0; item < k; ++item) {
                Problem p = items[item];
                p.t_max = t_max;
                const Result r = solve(p, Method::OUYANG_SHANG);
                ASSERT_EQ(status[item], static_cast<int>(r.status)) << "item " << item;
                EXPECT_EQ(r.status == Status::INVALID_INPUT, check_problem(p).error != InputError::NONE) << "item " << item;
                if (succeeded(r.status))
                    for (int j = 0; j < 8; ++j) {
                        if (!warm) EXPECT_TRUE(same_bits(tensions[8 * item + j], r.tensions[j])) << "item " << item;
                        EXPECT_NEAR(tensions[8 * item + j], r.tensions[j], 1e-9 * 540.0) << "item " << item;
                    }
            }
            EXPECT_EQ(status[3], static_cast<int>(Status::INVALID_INPUT));
            EXPECT_EQ(status[7], static_cast<int>(Status::INVALID_INPUT));
            EXPECT_EQ(status[9], static_cast<int>(bad_limits ? Status::INVALID_INPUT : Status::INFEASIBLE));
            EXPECT_EQ(status[0], static_cast<int>(bad_limits ? Status::INVALID_INPUT : Status::OPTIMAL));
        }
    }
}

// check_problem() names the same argument and entry as before it was split into check_pose() and
// check_shared().
TEST(KernelAgreement, InputCheckNamesTheFirstBadArgument) {
    Wrench w(6);
    w << 5.0, 5.5, 5.0, 0.5, 0.4, 0.5;
    Problem p = paper_robot(0.5, 0.5, 0.5, w);
    EXPECT_EQ(check_problem(p).error, InputError::NONE);
    p.t_max[2] = NAN;
    p.w[5] = NAN;
    p.A(1, 3) = INFINITY;
    InputCheck c = check_problem(p);
    EXPECT_STREQ(c.argument, "A");
    EXPECT_EQ(c.index, 1 * 8 + 3);
    p.A(1, 3) = 0.0;
    c = check_problem(p);
    EXPECT_STREQ(c.argument, "w");
    EXPECT_EQ(c.index, 5);
    p.w[5] = 0.0;
    c = check_problem(p);
    EXPECT_STREQ(c.argument, "t_max");
    EXPECT_EQ(c.index, 2);
    EXPECT_EQ(check_pose(p).error, InputError::NONE);
    EXPECT_EQ(check_shared(p).error, InputError::NOT_FINITE);
}

}  // namespace
