# mpsBenchmark -solution: CG + MueLu smoothed aggregation, one forward Gauss-Seidel sweep before the
# coarse correction and one backward sweep after it (a symmetric V-cycle at half the smoothing work
# of symmetric Gauss-Seidel on both sides), kept for up to 20 steps
solvers:
  p:
    solver: CG
    tolerance: 1e-8
    maxIter: 2000
    preconditioner:
      type: MueLu
      parameters:
        "multigrid algorithm": sa
        "smoother: pre type": RELAXATION
        "smoother: pre params":
          "relaxation: type": Gauss-Seidel
        "smoother: post type": RELAXATION
        "smoother: post params":
          "relaxation: type": Gauss-Seidel
          "relaxation: backward mode": true
        "coarse: max size": 500
        "aggregation: drop tol": 0.04
      reuse: {maxSteps: 20, iterationGrowth: 1.5}
