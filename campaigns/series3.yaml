name: series3
description: >
  Thesis Series 3 (Sec. 3.3.1, Tables 3.8, 3.9): a solid 60-element fibre, a_o = 10 um,
  G = 1000 1/s, rho_fw = 1500 kg/m^3 (Re_p = 0.15), no angular correction, extending upward
  from the origin; k_el = E / (eta G) from 2e6 (rigid) to 1e4 (deformation dominated).
  Trials 3a-3e run as the thesis's program did: its explicit scheme at its own time step with
  the listing's printed tridiagonal routine. Beside each, the model converged: the exact
  no-slip solve on li-bdf2 at three steps (<trial>/model/dt=..., Richardson in the report),
  and for 3c-3e the printed routine at half the step (<trial>/printed/dt=...), which shows
  its error falling with dt.
base:
  fibre: {elements: 60, outer_radius: 1.0e-5, wall_ratio: 0.0, wall_density: 1500.0,
          youngs_modulus: 2.0e6, inertia: cylinder}
  fluid: {viscosity: 1.0e-3, density: 1000.0, shear_rate: 1000.0}
  start: upward
  effects: [drag, inertia, stretching, bending, no_slip]
  integrator: {scheme: thesis, dt: 2.0e-6, tridiagonal: listing}
  stop: {angle_deg: 360}
  record: {every: 0.1}
trials:            # E = k_el eta G, so E in Pa equals k_el here
  3a: {fibre: {youngs_modulus: 2.0e6}, integrator: {dt: 2.0e-6}}
  3b: {fibre: {youngs_modulus: 1.0e6}, integrator: {dt: 5.0e-6}}
  3c: {fibre: {youngs_modulus: 5.0e5}, integrator: {dt: 1.0e-5}}
  3d: {fibre: {youngs_modulus: 1.0e5}, integrator: {dt: 5.0e-5}}
  3e: {fibre: {youngs_modulus: 1.0e4}, integrator: {dt: 2.0e-4}}
  3c/printed/dt=5e-06: {fibre: {youngs_modulus: 5.0e5}, integrator: {dt: 5.0e-6}}
  3d/printed/dt=2.5e-05: {fibre: {youngs_modulus: 1.0e5}, integrator: {dt: 2.5e-5}}
  3e/printed/dt=0.0001: {fibre: {youngs_modulus: 1.0e4}, integrator: {dt: 1.0e-4}}
  3a/model/dt=0.01: {fibre: {youngs_modulus: 2.0e6}, integrator: {scheme: li-bdf2, dt: 0.01, tridiagonal: exact}}
  3a/model/dt=0.005: {fibre: {youngs_modulus: 2.0e6}, integrator: {scheme: li-bdf2, dt: 0.005, tridiagonal: exact}}
  3a/model/dt=0.0025: {fibre: {youngs_modulus: 2.0e6}, integrator: {scheme: li-bdf2, dt: 0.0025, tridiagonal: exact}}
  3b/model/dt=0.01: {fibre: {youngs_modulus: 1.0e6}, integrator: {scheme: li-bdf2, dt: 0.01, tridiagonal: exact}}
  3b/model/dt=0.005: {fibre: {youngs_modulus: 1.0e6}, integrator: {scheme: li-bdf2, dt: 0.005, tridiagonal: exact}}
  3b/model/dt=0.0025: {fibre: {youngs_modulus: 1.0e6}, integrator: {scheme: li-bdf2, dt: 0.0025, tridiagonal: exact}}
  3c/model/dt=0.01: {fibre: {youngs_modulus: 5.0e5}, integrator: {scheme: li-bdf2, dt: 0.01, tridiagonal: exact}}
  3c/model/dt=0.005: {fibre: {youngs_modulus: 5.0e5}, integrator: {scheme: li-bdf2, dt: 0.005, tridiagonal: exact}}
  3c/model/dt=0.0025: {fibre: {youngs_modulus: 5.0e5}, integrator: {scheme: li-bdf2, dt: 0.0025, tridiagonal: exact}}
  3d/model/dt=0.01: {fibre: {youngs_modulus: 1.0e5}, integrator: {scheme: li-bdf2, dt: 0.01, tridiagonal: exact}}
  3d/model/dt=0.005: {fibre: {youngs_modulus: 1.0e5}, integrator: {scheme: li-bdf2, dt: 0.005, tridiagonal: exact}}
  3d/model/dt=0.0025: {fibre: {youngs_modulus: 1.0e5}, integrator: {scheme: li-bdf2, dt: 0.0025, tridiagonal: exact}}
  3e/model/dt=0.01: {fibre: {youngs_modulus: 1.0e4}, integrator: {scheme: li-bdf2, dt: 0.01, tridiagonal: exact}}
  3e/model/dt=0.005: {fibre: {youngs_modulus: 1.0e4}, integrator: {scheme: li-bdf2, dt: 0.005, tridiagonal: exact}}
  3e/model/dt=0.0025: {fibre: {youngs_modulus: 1.0e4}, integrator: {scheme: li-bdf2, dt: 0.0025, tridiagonal: exact}}
