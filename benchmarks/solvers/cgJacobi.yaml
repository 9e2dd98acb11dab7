# mpsBenchmark -solution: CG + Jacobi
solvers:
  p:
    solver: CG
    tolerance: 1e-8
    maxIter: 2000
    preconditioner:
      type: RELAXATION
      parameters:
        "relaxation: type": Jacobi
