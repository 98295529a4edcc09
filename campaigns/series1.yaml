name: series1
description: >
  Thesis Series 1 (Sec. 3.2.1, Tables 3.5-3.7): a rigid 10-element fibre, a_o = 100 um, G = 10 1/s,
  rho_fw = 1000 kg/m^3, E = 100 Pa (Re_p = 0.1, k_el = 1e4), dt = 1e-5. 1(a) and 1(b) use the
  Yamamoto-Matsuoka sphere inertia centred on the origin, 1(a) with the angular correction and the
  listing's printed tridiagonal routine (the only one that reproduces it); 1(c) uses cylinder
  inertia and extends upward from the origin, so it translates too.
base:
  fibre: {elements: 10, outer_radius: 1.0e-4, wall_ratio: 0.0, wall_density: 1000.0,
          youngs_modulus: 100.0, inertia: sphere}
  fluid: {viscosity: 1.0e-3, density: 1000.0, shear_rate: 10.0}
  start: centred
  effects: [drag, inertia, stretching, bending, no_slip]
  integrator: {scheme: thesis, dt: 1.0e-5, tridiagonal: exact}
  stop: {angle_deg: 360}
  record: {every: 0.1}
trials:
  1a: {effects: [drag, inertia, stretching, bending, no_slip, angular_correction],
       integrator: {tridiagonal: listing}}
  1a-exact: {effects: [drag, inertia, stretching, bending, no_slip, angular_correction]}
  1b: {}
  1c: {fibre: {inertia: cylinder}, start: upward, stop: {angle_deg: 360, t_end: 50.0}}
