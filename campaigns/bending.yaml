name: bending
description: >
  The N = 10 bending series of Sec. 3.4 (Table 3.12): the Trial 1(c) set-up (cylinders, upward,
  Re_p = 0.1, no angular correction, dt = 1e-5) with k_el = E / (eta G) from 50 to 10 000, run as
  the thesis's program did (the listing's printed tridiagonal routine); TG is compared with the
  rigid 45.6 and against both bending numbers (Eqs. 3.42, 3.43; Fig. 3.25). Table 3.13 (N = 60)
  comes from Series 3. Beside each, the model converged: the exact solve on li-bdf2 at three
  steps (<trial>/model/dt=...). Evidence for the lowest k_el, whose bonds stretch by up to 150 %:
  the printed routine at a quarter of the step, the bonds held at rest length (li-bdf2,
  inextensible), and k_el between the thesis's points.
base:
  fibre: {elements: 10, outer_radius: 1.0e-4, wall_ratio: 0.0, wall_density: 1000.0,
          youngs_modulus: 100.0, inertia: cylinder}
  fluid: {viscosity: 1.0e-3, density: 1000.0, shear_rate: 10.0}
  start: upward
  effects: [drag, inertia, stretching, bending, no_slip]
  integrator: {scheme: thesis, dt: 1.0e-5, tridiagonal: listing}
  stop: {angle_deg: 720}   # two turns: the second-turn period is evidence where the first is irregular
trials:            # E = k_el eta G = k_el / 100 Pa here
  k50: {fibre: {youngs_modulus: 0.5}}
  k100: {fibre: {youngs_modulus: 1.0}}
  k200: {fibre: {youngs_modulus: 2.0}}
  k500: {fibre: {youngs_modulus: 5.0}}
  k1000: {fibre: {youngs_modulus: 10.0}}
  k2000: {fibre: {youngs_modulus: 20.0}}
  k4000: {fibre: {youngs_modulus: 40.0}}
  k10000: {fibre: {youngs_modulus: 100.0}}
  k50/printed/dt=2.5e-06: {fibre: {youngs_modulus: 0.5}, integrator: {dt: 2.5e-6}}
  # the k_el the published periods at the low end would need: a ladder between the thesis's points
  k60: {fibre: {youngs_modulus: 0.6}}
  k70: {fibre: {youngs_modulus: 0.7}}
  k80: {fibre: {youngs_modulus: 0.8}}
  k90: {fibre: {youngs_modulus: 0.9}}
  k300: {fibre: {youngs_modulus: 3.0}}
  k50-inextensible: {fibre: {youngs_modulus: 0.5}, effects: [drag, inertia, inextensible, bending, no_slip],
                     integrator: {scheme: li-bdf2, dt: 1.0e-3, tridiagonal: exact}}
  k50/model/dt=0.01: {fibre: {youngs_modulus: 0.5}, integrator: {scheme: li-bdf2, dt: 0.01, tridiagonal: exact}}
  k50/model/dt=0.005: {fibre: {youngs_modulus: 0.5}, integrator: {scheme: li-bdf2, dt: 0.005, tridiagonal: exact}}
  k50/model/dt=0.0025: {fibre: {youngs_modulus: 0.5}, integrator: {scheme: li-bdf2, dt: 0.0025, tridiagonal: exact}}
  k100/model/dt=0.01: {fibre: {youngs_modulus: 1.0}, integrator: {scheme: li-bdf2, dt: 0.01, tridiagonal: exact}}
  k100/model/dt=0.005: {fibre: {youngs_modulus: 1.0}, integrator: {scheme: li-bdf2, dt: 0.005, tridiagonal: exact}}
  k100/model/dt=0.0025: {fibre: {youngs_modulus: 1.0}, integrator: {scheme: li-bdf2, dt: 0.0025, tridiagonal: exact}}
  k200/model/dt=0.01: {fibre: {youngs_modulus: 2.0}, integrator: {scheme: li-bdf2, dt: 0.01, tridiagonal: exact}}
  k200/model/dt=0.005: {fibre: {youngs_modulus: 2.0}, integrator: {scheme: li-bdf2, dt: 0.005, tridiagonal: exact}}
  k200/model/dt=0.0025: {fibre: {youngs_modulus: 2.0}, integrator: {scheme: li-bdf2, dt: 0.0025, tridiagonal: exact}}
  k500/model/dt=0.01: {fibre: {youngs_modulus: 5.0}, integrator: {scheme: li-bdf2, dt: 0.01, tridiagonal: exact}}
  k500/model/dt=0.005: {fibre: {youngs_modulus: 5.0}, integrator: {scheme: li-bdf2, dt: 0.005, tridiagonal: exact}}
  k500/model/dt=0.0025: {fibre: {youngs_modulus: 5.0}, integrator: {scheme: li-bdf2, dt: 0.0025, tridiagonal: exact}}
  k1000/model/dt=0.01: {fibre: {youngs_modulus: 10.0}, integrator: {scheme: li-bdf2, dt: 0.01, tridiagonal: exact}}
  k1000/model/dt=0.005: {fibre: {youngs_modulus: 10.0}, integrator: {scheme: li-bdf2, dt: 0.005, tridiagonal: exact}}
  k1000/model/dt=0.0025: {fibre: {youngs_modulus: 10.0}, integrator: {scheme: li-bdf2, dt: 0.0025, tridiagonal: exact}}
  k2000/model/dt=0.01: {fibre: {youngs_modulus: 20.0}, integrator: {scheme: li-bdf2, dt: 0.01, tridiagonal: exact}}
  k2000/model/dt=0.005: {fibre: {youngs_modulus: 20.0}, integrator: {scheme: li-bdf2, dt: 0.005, tridiagonal: exact}}
  k2000/model/dt=0.0025: {fibre: {youngs_modulus: 20.0}, integrator: {scheme: li-bdf2, dt: 0.0025, tridiagonal: exact}}
  k4000/model/dt=0.01: {fibre: {youngs_modulus: 40.0}, integrator: {scheme: li-bdf2, dt: 0.01, tridiagonal: exact}}
  k4000/model/dt=0.005: {fibre: {youngs_modulus: 40.0}, integrator: {scheme: li-bdf2, dt: 0.005, tridiagonal: exact}}
  k4000/model/dt=0.0025: {fibre: {youngs_modulus: 40.0}, integrator: {scheme: li-bdf2, dt: 0.0025, tridiagonal: exact}}
  k10000/model/dt=0.01: {fibre: {youngs_modulus: 100.0}, integrator: {scheme: li-bdf2, dt: 0.01, tridiagonal: exact}}
  k10000/model/dt=0.005: {fibre: {youngs_modulus: 100.0}, integrator: {scheme: li-bdf2, dt: 0.005, tridiagonal: exact}}
  k10000/model/dt=0.0025: {fibre: {youngs_modulus: 100.0}, integrator: {scheme: li-bdf2, dt: 0.0025, tridiagonal: exact}}
