# mpsBenchmark -solution: CG + incomplete Cholesky-like ILU(0)
solvers:
  p:
    solver: CG
    tolerance: 1e-8
    maxIter: 2000
    preconditioner:
      type: RILUK
      parameters:
        "fact: iluk level-of-fill": 0
