# mpsBenchmark -solution: CG + MueLu plain (unsmoothed) aggregation, symmetric Gauss-Seidel smoother, kept for up to 20 steps
solvers:
  p:
    solver: CG
    tolerance: 1e-8
    maxIter: 2000
    preconditioner:
      type: MueLu
      parameters:
        "multigrid algorithm": unsmoothed
        "smoother: type": RELAXATION
        "smoother: params":
          "relaxation: type": Symmetric Gauss-Seidel
        "coarse: max size": 500
      reuse: {maxSteps: 20, iterationGrowth: 1.5}
