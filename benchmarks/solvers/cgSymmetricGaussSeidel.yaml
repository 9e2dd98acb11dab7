# mpsBenchmark -solution: CG + symmetric Gauss-Seidel (the tutorials' default)
solvers:
  p:
    solver: CG
    tolerance: 1e-8
    maxIter: 2000
    preconditioner:
      type: RELAXATION
      parameters:
        "relaxation: type": Symmetric Gauss-Seidel
