// n0 and lambda on the initial lattice (method.md section 2).
#include "kernel/weight.H"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

using mps::kernel::computeLatticeConstants;

// The published table (refdata/mps_n0_lambda_lattice.csv) is printed to 6 decimals: agreement to
// half a unit in the last place is all the table can show.
TEST(latticeConstants, matchPublishedTable)
{
    std::ifstream in(MPS_TEST_DATA_DIR "/mps_n0_lambda_lattice.csv");
    ASSERT_TRUE(in) << "missing test/data/mps_n0_lambda_lattice.csv";
    std::string line;
    int rows = 0;
    while (std::getline(in, line))
    {
        if (line.empty() || line[0] == '#' || line[0] == 'd') continue;
        std::replace(line.begin(), line.end(), ',', ' ');
        std::istringstream s(line);
        int dim;
        double re, n0, lambda;
        ASSERT_TRUE(s >> dim >> re >> n0 >> lambda) << line;
        for (const double l0 : {1.0, 0.01})
        {
            const auto c = computeLatticeConstants(re * l0, l0, dim);
            EXPECT_NEAR(c.n0, n0, 5e-7) << "dim " << dim << ", re " << re << ", l0 " << l0;
            EXPECT_NEAR(c.lambda / (l0 * l0), lambda, 5e-7) << "dim " << dim << ", re " << re << ", l0 " << l0;
        }
        ++rows;
    }
    EXPECT_EQ(rows, 12);
}

// Closed forms, to 1e-10: in 2D at re = 2.1 l0 the neighbours are 4 at l0, 4 at sqrt(2) l0 and
// 4 at 2 l0; at re = 3.1 l0 add 8 at sqrt(5), 4 at sqrt(8) and 4 at 3 l0.
TEST(latticeConstants, closedForms2D)
{
    auto w = [](double r, double re) { return re / r - 1.0; };
    {
        const double re = 2.1;
        const double sw = 4 * w(1, re) + 4 * w(std::sqrt(2.0), re) + 4 * w(2, re);
        const double sr2w = 4 * w(1, re) + 4 * 2 * w(std::sqrt(2.0), re) + 4 * 4 * w(2, re);
        const auto c = computeLatticeConstants(re, 1.0, 2);
        EXPECT_NEAR(c.n0, sw, 1e-10);
        EXPECT_NEAR(c.lambda, sr2w / sw, 1e-10);
    }
    {
        const double re = 3.1;
        const double s2 = std::sqrt(2.0), s5 = std::sqrt(5.0), s8 = std::sqrt(8.0);
        const double sw = 4 * w(1, re) + 4 * w(s2, re) + 4 * w(2, re) + 8 * w(s5, re) + 4 * w(s8, re) + 4 * w(3, re);
        const double sr2w =
            4 * w(1, re) + 8 * w(s2, re) + 16 * w(2, re) + 40 * w(s5, re) + 32 * w(s8, re) + 36 * w(3, re);
        const auto c = computeLatticeConstants(re, 1.0, 2);
        EXPECT_NEAR(c.n0, sw, 1e-10);
        EXPECT_NEAR(c.lambda, sr2w / sw, 1e-10);
    }
}

TEST(weight, vanishesOutsideRadiusAndAtZero)
{
    EXPECT_DOUBLE_EQ(mps::kernel::weight(1.0, 2.1), 1.1);
    EXPECT_EQ(mps::kernel::weight(2.1, 2.1), 0.0);
    EXPECT_EQ(mps::kernel::weight(3.0, 2.1), 0.0);
    EXPECT_EQ(mps::kernel::weight(0.0, 2.1), 0.0);
}

TEST(latticeConstants, flatSurfaceSum)
{
    // The half stencil below a surface particle, re = 2.1 l0: four neighbours, at (0, -1),
    // (+-1, -1) and (0, -2) l0, give (2/n0) sum = 0.49235 / l0.
    const double l0 = 0.01, re = 2.1 * l0;
    const double n0 = mps::kernel::computeLatticeConstants(re, l0).n0;
    EXPECT_NEAR(2.0 / n0 * mps::kernel::flatSurfaceSum(re, l0) * l0, 0.49235, 1e-4);
}
