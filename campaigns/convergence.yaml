name: convergence
description: >
  Time-step convergence of Series 3 and 4 with the thesis scheme: each trial at half and a quarter
  of the thesis's time step, for Richardson extrapolation of TG (the scheme is first order in dt).
  Same scenes as series3.yaml and series4.yaml otherwise, without recorded frames.
base:
  fibre: {elements: 60, outer_radius: 1.0e-5, wall_ratio: 0.0, wall_density: 1500.0,
          youngs_modulus: 2.0e6, inertia: cylinder}
  fluid: {viscosity: 1.0e-3, density: 1000.0, shear_rate: 1000.0}
  start: upward
  effects: [drag, inertia, stretching, bending, no_slip]
  integrator: {scheme: thesis, dt: 1.0e-6}
  stop: {angle_deg: 360}
trials:
  3a-dt/2: {fibre: {youngs_modulus: 2.0e+06}, integrator: {dt: 1.000e-06}}
  3a-dt/4: {fibre: {youngs_modulus: 2.0e+06}, integrator: {dt: 5.000e-07}}
  3b-dt/2: {fibre: {youngs_modulus: 1.0e+06}, integrator: {dt: 2.500e-06}}
  3b-dt/4: {fibre: {youngs_modulus: 1.0e+06}, integrator: {dt: 1.250e-06}}
  3c-dt/2: {fibre: {youngs_modulus: 5.0e+05}, integrator: {dt: 5.000e-06}}
  3c-dt/4: {fibre: {youngs_modulus: 5.0e+05}, integrator: {dt: 2.500e-06}}
  3d-dt/2: {fibre: {youngs_modulus: 1.0e+05}, integrator: {dt: 2.500e-05}}
  3d-dt/4: {fibre: {youngs_modulus: 1.0e+05}, integrator: {dt: 1.250e-05}}
  3e-dt/2: {fibre: {youngs_modulus: 1.0e+04}, integrator: {dt: 1.000e-04}}
  3e-dt/4: {fibre: {youngs_modulus: 1.0e+04}, integrator: {dt: 5.000e-05}}
  4a-dt/2: {fibre: {youngs_modulus: 5.0e5, kinks: [{at: 0.16666667, factor: 0.2}]}, integrator: {dt: 5.000e-06}}
  4a-dt/4: {fibre: {youngs_modulus: 5.0e5, kinks: [{at: 0.16666667, factor: 0.2}]}, integrator: {dt: 2.500e-06}}
  4b-dt/2: {fibre: {youngs_modulus: 5.0e5, kinks: [{at: 0.33333333, factor: 0.2}]}, integrator: {dt: 5.000e-06}}
  4b-dt/4: {fibre: {youngs_modulus: 5.0e5, kinks: [{at: 0.33333333, factor: 0.2}]}, integrator: {dt: 2.500e-06}}
  4c-dt/2: {fibre: {youngs_modulus: 5.0e5, kinks: [{at: 0.5, factor: 0.2}]}, integrator: {dt: 5.000e-06}}
  4c-dt/4: {fibre: {youngs_modulus: 5.0e5, kinks: [{at: 0.5, factor: 0.2}]}, integrator: {dt: 2.500e-06}}
  4d-dt/2: {fibre: {youngs_modulus: 5.0e5, kinks: [{at: 0.66666667, factor: 0.2}]}, integrator: {dt: 5.000e-06}}
  4d-dt/4: {fibre: {youngs_modulus: 5.0e5, kinks: [{at: 0.66666667, factor: 0.2}]}, integrator: {dt: 2.500e-06}}
  4e-dt/2: {fibre: {youngs_modulus: 5.0e5, kinks: [{at: 0.83333333, factor: 0.2}]}, integrator: {dt: 5.000e-06}}
  4e-dt/4: {fibre: {youngs_modulus: 5.0e5, kinks: [{at: 0.83333333, factor: 0.2}]}, integrator: {dt: 2.500e-06}}
