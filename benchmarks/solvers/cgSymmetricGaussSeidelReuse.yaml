# mpsBenchmark -solution: CG + symmetric Gauss-Seidel (the tutorials' default), kept for up to 20 steps
solvers:
  p:
    solver: CG
    tolerance: 1e-8
    maxIter: 2000
    preconditioner:
      type: RELAXATION
      parameters:
        "relaxation: type": Symmetric Gauss-Seidel
      reuse: {maxSteps: 20, iterationGrowth: 1.5}
