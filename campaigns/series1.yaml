name: series1
description: >
  Thesis Series 1 (Sec. 3.2.1, Tables 3.5-3.7): a rigid 10-element fibre, a_o = 100 um, G = 10 1/s,
  rho_fw = 1000 kg/m^3, E = 100 Pa (Re_p = 0.1, k_el = 1e4), dt = 1e-5, run as the thesis's program
  did, with the listing's printed tridiagonal routine. 1(a) and 1(b) use the Yamamoto-Matsuoka
  sphere inertia centred on the origin, 1(a) with the angular correction; 1(c) uses cylinder
  inertia and extends upward from the origin, so it translates too. Beside each, the model
  converged (<trial>/model/dt=...): the exact no-slip solve on li-bdf2 at three steps; with the
  angular correction (only the thesis scheme has it) on the thesis scheme at dt, dt/2 and dt/4,
  which shows that the correction has no limit as dt -> 0; and 1(b) with the printed routine at
  half the step (1b/printed/dt=...).
base:
  fibre: {elements: 10, outer_radius: 1.0e-4, wall_ratio: 0.0, wall_density: 1000.0,
          youngs_modulus: 100.0, inertia: sphere}
  fluid: {viscosity: 1.0e-3, density: 1000.0, shear_rate: 10.0}
  start: centred
  effects: [drag, inertia, stretching, bending, no_slip]
  integrator: {scheme: thesis, dt: 1.0e-5, tridiagonal: listing}
  stop: {angle_deg: 360}
  record: {every: 0.1}
trials:
  1a: {effects: [drag, inertia, stretching, bending, no_slip, angular_correction]}
  1b: {}
  1c: {fibre: {inertia: cylinder}, start: upward, stop: {angle_deg: 360, t_end: 50.0}}
  1b/printed/dt=5e-06: {integrator: {dt: 5.0e-6}}
  1a/model/dt=1e-05: {effects: [drag, inertia, stretching, bending, no_slip, angular_correction],
                      integrator: {dt: 1.0e-5, tridiagonal: exact}}
  1a/model/dt=5e-06: {effects: [drag, inertia, stretching, bending, no_slip, angular_correction],
                      integrator: {dt: 5.0e-6, tridiagonal: exact}}
  1a/model/dt=2.5e-06: {effects: [drag, inertia, stretching, bending, no_slip, angular_correction],
                        integrator: {dt: 2.5e-6, tridiagonal: exact}}
  1b/model/dt=0.01: {integrator: {scheme: li-bdf2, dt: 0.01, tridiagonal: exact}}
  1b/model/dt=0.005: {integrator: {scheme: li-bdf2, dt: 0.005, tridiagonal: exact}}
  1b/model/dt=0.0025: {integrator: {scheme: li-bdf2, dt: 0.0025, tridiagonal: exact}}
  1c/model/dt=0.01: {fibre: {inertia: cylinder}, start: upward, stop: {angle_deg: 360, t_end: 50.0},
                     integrator: {scheme: li-bdf2, dt: 0.01, tridiagonal: exact}}
  1c/model/dt=0.005: {fibre: {inertia: cylinder}, start: upward, stop: {angle_deg: 360, t_end: 50.0},
                      integrator: {scheme: li-bdf2, dt: 0.005, tridiagonal: exact}}
  1c/model/dt=0.0025: {fibre: {inertia: cylinder}, start: upward, stop: {angle_deg: 360, t_end: 50.0},
                       integrator: {scheme: li-bdf2, dt: 0.0025, tridiagonal: exact}}
