# mpsBenchmark -solution: CG + MueLu plain (unsmoothed) aggregation, symmetric Gauss-Seidel smoother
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
