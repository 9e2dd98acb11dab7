# mpsBenchmark -solution: CG + MueLu smoothed aggregation, Chebyshev smoother
solvers:
  p:
    solver: CG
    tolerance: 1e-8
    maxIter: 2000
    preconditioner:
      type: MueLu
      parameters:
        "multigrid algorithm": sa
        "smoother: type": CHEBYSHEV
        "coarse: max size": 500
