name: starts
description: >
  Sec. 3.5 ("Stability of the Model"): the thesis found its program unstable when the fibre was
  not initially aligned vertically, the axial force growing first. Trials 1(a), 1(b), 3(d) and 3(e)
  as the thesis ran them (its scheme, its dt, the listing's printed tridiagonal routine; 1(a) with
  the angular correction), and the stiff 3(a) over its first t* = 20, started tilted from the
  vertical, clockwise (the way the flow turns the fibre) and counter-clockwise, each stopped after
  one turn or at the time an upright start needs for it. The trials named '<trial>/theta=0' leave
  every element's angle at 0 whatever the tilt, as the listing initialises it (App. F). A run
  that blows up is recorded diverged, with the bond, the time and the quantity.
base:
  fibre: {elements: 10, outer_radius: 1.0e-4, wall_ratio: 0.0, wall_density: 1000.0,
          youngs_modulus: 100.0, inertia: sphere}
  fluid: {viscosity: 1.0e-3, density: 1000.0, shear_rate: 10.0}
  start: {tilt_deg: 30.0, anchor: centred}
  effects: [drag, inertia, stretching, bending, no_slip]
  integrator: {scheme: thesis, dt: 1.0e-5, tridiagonal: listing}
  stop: {angle_deg: 360, t_end: 60.0}
trials:
  1a: {effects: [drag, inertia, stretching, bending, no_slip, angular_correction]}
  1b: {}
  1a/theta=0: {effects: [drag, inertia, stretching, bending, no_slip, angular_correction],
               start: {element_angles: zero}}
  1b/theta=0: {start: {element_angles: zero}}
  3a: {fibre: {elements: 60, outer_radius: 1.0e-5, wall_density: 1500.0, youngs_modulus: 2.0e6, inertia: cylinder},
       fluid: {shear_rate: 1000.0}, start: {anchor: upward}, integrator: {dt: 2.0e-6}, stop: {t_end: 20.0}}
  3d: {fibre: {elements: 60, outer_radius: 1.0e-5, wall_density: 1500.0, youngs_modulus: 1.0e5, inertia: cylinder},
       fluid: {shear_rate: 1000.0}, start: {anchor: upward}, integrator: {dt: 5.0e-5}, stop: {t_end: 260.0}}
  3e: {fibre: {elements: 60, outer_radius: 1.0e-5, wall_density: 1500.0, youngs_modulus: 1.0e4, inertia: cylinder},
       fluid: {shear_rate: 1000.0}, start: {anchor: upward}, integrator: {dt: 2.0e-4}, stop: {t_end: 180.0}}
sweep:
  start.tilt_deg: [-60.0, -30.0, 30.0, 60.0]
