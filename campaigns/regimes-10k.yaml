name: regimes-10k
description: >
  The regime map at scale (issue 16): 10 000 runs, N = 10 to 100 in steps of 10, each at 1000
  elasto-viscous numbers mu_bar (the chain's own drag) from 1e2 to 1e6, one turn each from
  upright, overdamped and inextensible, with a slight C bend (curvature 1e-4 / a_o) to break
  the model's point symmetry; li-euler with error-controlled steps (tol 1e-4 fibre lengths),
  which reads the same classes as li-bdf2 at dt = 0.01 at a tenth to a twentieth of its cost.
  A run stops once its class is decided (stop.classified: half a turn, straight again).
  Each row's orbit_class, buckling_shape and their evidence make the map.
base:
  fibre: {elements: 20, mu_bar: 1.0e3, Re_p: 0.01}
  start: {tilt_deg: 0.0, anchor: centred, shape: arc, curvature: 1.0e-4}
  effects: [drag, inextensible, bending, no_slip]
  integrator: {scheme: li-euler, adaptive: {tol: 1.0e-4}}
  stop: {angle_deg: 360, classified: true}
sweep:
  fibre.elements: [10, 20, 30, 40, 50, 60, 70, 80, 90, 100]
  fibre.mu_bar: {logspace: [1.0e2, 1.0e6, 1000]}
