# mpsBenchmark -solution: CG + Chebyshev (degree 3)
solvers:
  p:
    solver: CG
    tolerance: 1e-8
    maxIter: 2000
    preconditioner:
      type: CHEBYSHEV
      parameters:
        "chebyshev: degree": 3
