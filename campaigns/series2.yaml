name: series2
description: >
  Thesis Series 2 (Appendix E, Table E.15): the Trial 1(c) set-up (N = 10, cylinders, upward,
  a_o = 100 um, G = 10 1/s, E = 100 Pa) with Re_p = a_o^2 rho_fw G / eta from 0.001 to 1 set by the
  wall density (10 to 10 000 kg/m^3), run as the thesis's program did (the listing's printed
  tridiagonal routine, dt = 1e-5). 2(a)-2(f) use the angular correction; 2(g)-2(i) do without.
  C_rot uses the wall density (Appendix A), the only choice that reproduces the table. Beside
  each trial, the model with the exact solve (<trial>/model/dt=...): converged on li-bdf2 at
  three steps without the correction; with it, on the thesis scheme at the thesis's dt only (the
  correction has no limit as dt -> 0: Trial 1(a)'s ladder in series1.yaml shows it); and 2(c)
  with the printed routine at half the step.
base:
  fibre: {elements: 10, outer_radius: 1.0e-4, wall_ratio: 0.0, wall_density: 1000.0,
          youngs_modulus: 100.0, inertia: cylinder}
  fluid: {viscosity: 1.0e-3, density: 1000.0, shear_rate: 10.0}
  start: upward
  effects: [drag, inertia, stretching, bending, no_slip, angular_correction]
  integrator: {scheme: thesis, dt: 1.0e-5, tridiagonal: listing}
  stop: {angle_deg: 360}
trials:
  2a: {fibre: {wall_density: 10.0}}
  2b: {fibre: {wall_density: 100.0}}
  2c: {fibre: {wall_density: 1000.0}}
  2d: {fibre: {wall_density: 1500.0}}
  2e: {fibre: {wall_density: 3000.0}}
  2f: {fibre: {wall_density: 10000.0}}
  2g: {fibre: {wall_density: 10.0}, effects: [drag, inertia, stretching, bending, no_slip]}
  2h: {fibre: {wall_density: 1000.0}, effects: [drag, inertia, stretching, bending, no_slip]}
  2i: {fibre: {wall_density: 10000.0}, effects: [drag, inertia, stretching, bending, no_slip]}
  2c/printed/dt=5e-06: {fibre: {wall_density: 1000.0}, integrator: {dt: 5.0e-6}}
  2a/model/dt=1e-05: {fibre: {wall_density: 10.0}, integrator: {dt: 1.0e-5, tridiagonal: exact}}
  2b/model/dt=1e-05: {fibre: {wall_density: 100.0}, integrator: {dt: 1.0e-5, tridiagonal: exact}}
  2c/model/dt=1e-05: {fibre: {wall_density: 1000.0}, integrator: {dt: 1.0e-5, tridiagonal: exact}}
  2d/model/dt=1e-05: {fibre: {wall_density: 1500.0}, integrator: {dt: 1.0e-5, tridiagonal: exact}}
  2e/model/dt=1e-05: {fibre: {wall_density: 3000.0}, integrator: {dt: 1.0e-5, tridiagonal: exact}}
  2f/model/dt=1e-05: {fibre: {wall_density: 10000.0}, integrator: {dt: 1.0e-5, tridiagonal: exact}}
  2g/model/dt=0.01: {fibre: {wall_density: 10.0}, effects: [drag, inertia, stretching, bending, no_slip],
                    integrator: {scheme: li-bdf2, dt: 0.01, tridiagonal: exact}}
  2g/model/dt=0.005: {fibre: {wall_density: 10.0}, effects: [drag, inertia, stretching, bending, no_slip],
                    integrator: {scheme: li-bdf2, dt: 0.005, tridiagonal: exact}}
  2g/model/dt=0.0025: {fibre: {wall_density: 10.0}, effects: [drag, inertia, stretching, bending, no_slip],
                    integrator: {scheme: li-bdf2, dt: 0.0025, tridiagonal: exact}}
  2h/model/dt=0.01: {fibre: {wall_density: 1000.0}, effects: [drag, inertia, stretching, bending, no_slip],
                    integrator: {scheme: li-bdf2, dt: 0.01, tridiagonal: exact}}
  2h/model/dt=0.005: {fibre: {wall_density: 1000.0}, effects: [drag, inertia, stretching, bending, no_slip],
                    integrator: {scheme: li-bdf2, dt: 0.005, tridiagonal: exact}}
  2h/model/dt=0.0025: {fibre: {wall_density: 1000.0}, effects: [drag, inertia, stretching, bending, no_slip],
                    integrator: {scheme: li-bdf2, dt: 0.0025, tridiagonal: exact}}
  2i/model/dt=0.01: {fibre: {wall_density: 10000.0}, effects: [drag, inertia, stretching, bending, no_slip],
                    integrator: {scheme: li-bdf2, dt: 0.01, tridiagonal: exact}}
  2i/model/dt=0.005: {fibre: {wall_density: 10000.0}, effects: [drag, inertia, stretching, bending, no_slip],
                    integrator: {scheme: li-bdf2, dt: 0.005, tridiagonal: exact}}
  2i/model/dt=0.0025: {fibre: {wall_density: 10000.0}, effects: [drag, inertia, stretching, bending, no_slip],
                    integrator: {scheme: li-bdf2, dt: 0.0025, tridiagonal: exact}}
