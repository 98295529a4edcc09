name: suspension-friction
description: >
  Does friction alone flocculate? (Schmid & Klingenberg, PRL 84, 2000.) 100 flexible fibres of
  N = 20 at n L^3 = 20 in simple shear, no attraction, the friction coefficient swept, three
  seeded boxes each (replicates); the floc index, eta_sp and the contacts per fibre after the
  first fifth of the run, with their means and 95 % intervals over the replicates.
base:
  fibre: {elements: 20, k_el: 3000.0, Re_p: 0.1}
  space: 3d
  effects: [drag, inextensible, bending, no_slip, contacts]
  contacts: {friction: 0.5}
  suspension: {fibres: 100, nL3: 20, placement: random, clearance: 0.05}
  integrator: {scheme: li-bdf2, dt: auto}
  stop: {t_end: 40.0}
  record: {every: 0.5}
sweep:
  contacts.friction: [0.0, 0.5, 2.0]
replicates: 3
