// GoogleTest main: MPI and Kokkos stay up for the whole run (Tpetra needs a ScopeGuard).
#include "pressure/pressureSolver.H"

#include <gtest/gtest.h>

int main(int argc, char* argv[])
{
    mps::pressure::parallelSession mpi(argc, argv);
    ::testing::InitGoogleTest(&argc, argv);
    return RUN_ALL_TESTS();
}
