name: series4
description: >
  Thesis Series 4 (Sec. 3.3.2, Table 3.11): Trial 3(c) (N = 60, k_el = 5e5, Re_p = 0.15,
  dt = 1e-5) with one kink, its bending constant 20 % of the rest, at 1/6, 1/3, 1/2, 2/3 and 5/6 of
  the length from element 1's end (bonds 10, 20, 30, 40, 50), run as the thesis's program did
  (the listing's printed tridiagonal routine). The thesis found every period equal to 3(c)'s and
  an asymmetric snake turn for an off-centre kink. Beside each, the model converged: the exact
  solve on li-bdf2 at three steps (<trial>/model/dt=...).
base:
  fibre: {elements: 60, outer_radius: 1.0e-5, wall_ratio: 0.0, wall_density: 1500.0,
          youngs_modulus: 5.0e5, inertia: cylinder}
  fluid: {viscosity: 1.0e-3, density: 1000.0, shear_rate: 1000.0}
  start: upward
  effects: [drag, inertia, stretching, bending, no_slip]
  integrator: {scheme: thesis, dt: 1.0e-5, tridiagonal: listing}
  stop: {angle_deg: 360}
  record: {every: 0.1}
trials:
  4a: {fibre: {kinks: [{at: 0.16666667, factor: 0.2}]}}
  4b: {fibre: {kinks: [{at: 0.33333333, factor: 0.2}]}}
  4c: {fibre: {kinks: [{at: 0.5, factor: 0.2}]}}
  4d: {fibre: {kinks: [{at: 0.66666667, factor: 0.2}]}}
  4e: {fibre: {kinks: [{at: 0.83333333, factor: 0.2}]}}
  4a/model/dt=0.01: {fibre: {kinks: [{at: 0.16666667, factor: 0.2}]}, integrator: {scheme: li-bdf2, dt: 0.01, tridiagonal: exact}}
  4a/model/dt=0.005: {fibre: {kinks: [{at: 0.16666667, factor: 0.2}]}, integrator: {scheme: li-bdf2, dt: 0.005, tridiagonal: exact}}
  4a/model/dt=0.0025: {fibre: {kinks: [{at: 0.16666667, factor: 0.2}]}, integrator: {scheme: li-bdf2, dt: 0.0025, tridiagonal: exact}}
  4b/model/dt=0.01: {fibre: {kinks: [{at: 0.33333333, factor: 0.2}]}, integrator: {scheme: li-bdf2, dt: 0.01, tridiagonal: exact}}
  4b/model/dt=0.005: {fibre: {kinks: [{at: 0.33333333, factor: 0.2}]}, integrator: {scheme: li-bdf2, dt: 0.005, tridiagonal: exact}}
  4b/model/dt=0.0025: {fibre: {kinks: [{at: 0.33333333, factor: 0.2}]}, integrator: {scheme: li-bdf2, dt: 0.0025, tridiagonal: exact}}
  4c/model/dt=0.01: {fibre: {kinks: [{at: 0.5, factor: 0.2}]}, integrator: {scheme: li-bdf2, dt: 0.01, tridiagonal: exact}}
  4c/model/dt=0.005: {fibre: {kinks: [{at: 0.5, factor: 0.2}]}, integrator: {scheme: li-bdf2, dt: 0.005, tridiagonal: exact}}
  4c/model/dt=0.0025: {fibre: {kinks: [{at: 0.5, factor: 0.2}]}, integrator: {scheme: li-bdf2, dt: 0.0025, tridiagonal: exact}}
  4d/model/dt=0.01: {fibre: {kinks: [{at: 0.66666667, factor: 0.2}]}, integrator: {scheme: li-bdf2, dt: 0.01, tridiagonal: exact}}
  4d/model/dt=0.005: {fibre: {kinks: [{at: 0.66666667, factor: 0.2}]}, integrator: {scheme: li-bdf2, dt: 0.005, tridiagonal: exact}}
  4d/model/dt=0.0025: {fibre: {kinks: [{at: 0.66666667, factor: 0.2}]}, integrator: {scheme: li-bdf2, dt: 0.0025, tridiagonal: exact}}
  4e/model/dt=0.01: {fibre: {kinks: [{at: 0.83333333, factor: 0.2}]}, integrator: {scheme: li-bdf2, dt: 0.01, tridiagonal: exact}}
  4e/model/dt=0.005: {fibre: {kinks: [{at: 0.83333333, factor: 0.2}]}, integrator: {scheme: li-bdf2, dt: 0.005, tridiagonal: exact}}
  4e/model/dt=0.0025: {fibre: {kinks: [{at: 0.83333333, factor: 0.2}]}, integrator: {scheme: li-bdf2, dt: 0.0025, tridiagonal: exact}}
