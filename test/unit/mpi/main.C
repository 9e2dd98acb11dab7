// GoogleTest main of the tests that run on several MPI ranks (ctest runs them with mpirun -np 1 to
// 4). Every rank runs every test; only rank 0 prints, and a failure on any rank fails the run.
#include "parallel/communicator.H"
#include "pressure/pressureSolver.H"

#include <gtest/gtest.h>

int main(int argc, char* argv[])
{
    mps::pressure::parallelSession mpi(argc, argv);
    ::testing::InitGoogleTest(&argc, argv);
    const mps::parallel::communicator comm = mps::parallel::communicator::world();
    if (!comm.master())
    {
        auto& listeners = ::testing::UnitTest::GetInstance()->listeners();
        delete listeners.Release(listeners.default_result_printer());
    }
    const int failed = RUN_ALL_TESTS();
    // The exit status of every rank is the worst one (mpirun reports the first non-zero).
    return comm.any(failed != 0) ? 1 : 0;
}
