# mpsBenchmark -solution: CG + no preconditioner
solvers:
  p:
    solver: CG
    tolerance: 1e-8
    maxIter: 2000
    preconditioner:
      type: none
