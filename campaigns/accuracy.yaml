name: accuracy
description: >
  What accuracy costs in time: Trials 1(b), 3(a), 3(c), 3(d) and 3(e) with every scheme and a
  ladder of time steps (the thesis scheme below its stability bound, the linearly implicit
  schemes from 0.04 down) and of tolerances for the adaptive scheme. The reference for each
  trial is li-bdf2 at dt = 0.00125 extrapolated with 0.0025 (Richardson, second order); trials
  named 'ref' are those two runs. Frames every 0.5 t* give the trajectory error.
base:
  fibre: {elements: 10, k_el: 1.0e4, Re_p: 0.1}
  start: upward
  effects: [drag, inertia, stretching, bending, no_slip]
  integrator: {scheme: thesis, dt: 1.0e-5}
  stop: {angle_deg: 360}
  record: {every: 0.5}
trials:
  # Trial 1b
  1b/thesis/dt=0.0002: {fibre: {elements: 10, k_el: 1.0e4, Re_p: 0.1, inertia: sphere}, start: centred, integrator: {scheme: thesis, dt: 2.0000e-04}}
  1b/thesis/dt=0.0001: {fibre: {elements: 10, k_el: 1.0e4, Re_p: 0.1, inertia: sphere}, start: centred, integrator: {scheme: thesis, dt: 1.0000e-04}}
  1b/thesis/dt=5e-05: {fibre: {elements: 10, k_el: 1.0e4, Re_p: 0.1, inertia: sphere}, start: centred, integrator: {scheme: thesis, dt: 5.0000e-05}}
  1b/thesis/dt=2.5e-05: {fibre: {elements: 10, k_el: 1.0e4, Re_p: 0.1, inertia: sphere}, start: centred, integrator: {scheme: thesis, dt: 2.5000e-05}}
  1b/li-euler/dt=0.04: {fibre: {elements: 10, k_el: 1.0e4, Re_p: 0.1, inertia: sphere}, start: centred, integrator: {scheme: li-euler, dt: 4.0000e-02}}
  1b/li-euler/dt=0.02: {fibre: {elements: 10, k_el: 1.0e4, Re_p: 0.1, inertia: sphere}, start: centred, integrator: {scheme: li-euler, dt: 2.0000e-02}}
  1b/li-euler/dt=0.01: {fibre: {elements: 10, k_el: 1.0e4, Re_p: 0.1, inertia: sphere}, start: centred, integrator: {scheme: li-euler, dt: 1.0000e-02}}
  1b/li-euler/dt=0.005: {fibre: {elements: 10, k_el: 1.0e4, Re_p: 0.1, inertia: sphere}, start: centred, integrator: {scheme: li-euler, dt: 5.0000e-03}}
  1b/li-euler/dt=0.0025: {fibre: {elements: 10, k_el: 1.0e4, Re_p: 0.1, inertia: sphere}, start: centred, integrator: {scheme: li-euler, dt: 2.5000e-03}}
  1b/li-bdf2/dt=0.04: {fibre: {elements: 10, k_el: 1.0e4, Re_p: 0.1, inertia: sphere}, start: centred, integrator: {scheme: li-bdf2, dt: 4.0000e-02}}
  1b/li-bdf2/dt=0.02: {fibre: {elements: 10, k_el: 1.0e4, Re_p: 0.1, inertia: sphere}, start: centred, integrator: {scheme: li-bdf2, dt: 2.0000e-02}}
  1b/li-bdf2/dt=0.01: {fibre: {elements: 10, k_el: 1.0e4, Re_p: 0.1, inertia: sphere}, start: centred, integrator: {scheme: li-bdf2, dt: 1.0000e-02}}
  1b/li-bdf2/dt=0.005: {fibre: {elements: 10, k_el: 1.0e4, Re_p: 0.1, inertia: sphere}, start: centred, integrator: {scheme: li-bdf2, dt: 5.0000e-03}}
  1b/li-bdf2/dt=0.0025: {fibre: {elements: 10, k_el: 1.0e4, Re_p: 0.1, inertia: sphere}, start: centred, integrator: {scheme: li-bdf2, dt: 2.5000e-03}}
  1b/adaptive/tol=0.0001: {fibre: {elements: 10, k_el: 1.0e4, Re_p: 0.1, inertia: sphere}, start: centred, integrator: {scheme: li-euler, dt: null, adaptive: {tol: 1.0e-04}}}
  1b/adaptive/tol=1e-05: {fibre: {elements: 10, k_el: 1.0e4, Re_p: 0.1, inertia: sphere}, start: centred, integrator: {scheme: li-euler, dt: null, adaptive: {tol: 1.0e-05}}}
  1b/adaptive/tol=1e-06: {fibre: {elements: 10, k_el: 1.0e4, Re_p: 0.1, inertia: sphere}, start: centred, integrator: {scheme: li-euler, dt: null, adaptive: {tol: 1.0e-06}}}
  1b/adaptive/tol=1e-07: {fibre: {elements: 10, k_el: 1.0e4, Re_p: 0.1, inertia: sphere}, start: centred, integrator: {scheme: li-euler, dt: null, adaptive: {tol: 1.0e-07}}}
  1b/ref/dt=0.00125: {fibre: {elements: 10, k_el: 1.0e4, Re_p: 0.1, inertia: sphere}, start: centred, integrator: {scheme: li-bdf2, dt: 1.2500e-03}}
  # Trial 3a
  3a/thesis/dt=2e-06: {fibre: {elements: 60, k_el: 2.0e6, Re_p: 0.15}, start: upward, integrator: {scheme: thesis, dt: 2.0000e-06}}
  3a/li-euler/dt=0.04: {fibre: {elements: 60, k_el: 2.0e6, Re_p: 0.15}, start: upward, integrator: {scheme: li-euler, dt: 4.0000e-02}}
  3a/li-euler/dt=0.02: {fibre: {elements: 60, k_el: 2.0e6, Re_p: 0.15}, start: upward, integrator: {scheme: li-euler, dt: 2.0000e-02}}
  3a/li-euler/dt=0.01: {fibre: {elements: 60, k_el: 2.0e6, Re_p: 0.15}, start: upward, integrator: {scheme: li-euler, dt: 1.0000e-02}}
  3a/li-euler/dt=0.005: {fibre: {elements: 60, k_el: 2.0e6, Re_p: 0.15}, start: upward, integrator: {scheme: li-euler, dt: 5.0000e-03}}
  3a/li-euler/dt=0.0025: {fibre: {elements: 60, k_el: 2.0e6, Re_p: 0.15}, start: upward, integrator: {scheme: li-euler, dt: 2.5000e-03}}
  3a/li-bdf2/dt=0.04: {fibre: {elements: 60, k_el: 2.0e6, Re_p: 0.15}, start: upward, integrator: {scheme: li-bdf2, dt: 4.0000e-02}}
  3a/li-bdf2/dt=0.02: {fibre: {elements: 60, k_el: 2.0e6, Re_p: 0.15}, start: upward, integrator: {scheme: li-bdf2, dt: 2.0000e-02}}
  3a/li-bdf2/dt=0.01: {fibre: {elements: 60, k_el: 2.0e6, Re_p: 0.15}, start: upward, integrator: {scheme: li-bdf2, dt: 1.0000e-02}}
  3a/li-bdf2/dt=0.005: {fibre: {elements: 60, k_el: 2.0e6, Re_p: 0.15}, start: upward, integrator: {scheme: li-bdf2, dt: 5.0000e-03}}
  3a/li-bdf2/dt=0.0025: {fibre: {elements: 60, k_el: 2.0e6, Re_p: 0.15}, start: upward, integrator: {scheme: li-bdf2, dt: 2.5000e-03}}
  3a/adaptive/tol=0.0001: {fibre: {elements: 60, k_el: 2.0e6, Re_p: 0.15}, start: upward, integrator: {scheme: li-euler, dt: null, adaptive: {tol: 1.0e-04}}}
  3a/adaptive/tol=1e-05: {fibre: {elements: 60, k_el: 2.0e6, Re_p: 0.15}, start: upward, integrator: {scheme: li-euler, dt: null, adaptive: {tol: 1.0e-05}}}
  3a/adaptive/tol=1e-06: {fibre: {elements: 60, k_el: 2.0e6, Re_p: 0.15}, start: upward, integrator: {scheme: li-euler, dt: null, adaptive: {tol: 1.0e-06}}}
  3a/adaptive/tol=1e-07: {fibre: {elements: 60, k_el: 2.0e6, Re_p: 0.15}, start: upward, integrator: {scheme: li-euler, dt: null, adaptive: {tol: 1.0e-07}}}
  3a/ref/dt=0.00125: {fibre: {elements: 60, k_el: 2.0e6, Re_p: 0.15}, start: upward, integrator: {scheme: li-bdf2, dt: 1.2500e-03}}
  # Trial 3c
  3c/thesis/dt=1e-05: {fibre: {elements: 60, k_el: 5.0e5, Re_p: 0.15}, start: upward, integrator: {scheme: thesis, dt: 1.0000e-05}}
  3c/thesis/dt=5e-06: {fibre: {elements: 60, k_el: 5.0e5, Re_p: 0.15}, start: upward, integrator: {scheme: thesis, dt: 5.0000e-06}}
  3c/li-euler/dt=0.04: {fibre: {elements: 60, k_el: 5.0e5, Re_p: 0.15}, start: upward, integrator: {scheme: li-euler, dt: 4.0000e-02}}
  3c/li-euler/dt=0.02: {fibre: {elements: 60, k_el: 5.0e5, Re_p: 0.15}, start: upward, integrator: {scheme: li-euler, dt: 2.0000e-02}}
  3c/li-euler/dt=0.01: {fibre: {elements: 60, k_el: 5.0e5, Re_p: 0.15}, start: upward, integrator: {scheme: li-euler, dt: 1.0000e-02}}
  3c/li-euler/dt=0.005: {fibre: {elements: 60, k_el: 5.0e5, Re_p: 0.15}, start: upward, integrator: {scheme: li-euler, dt: 5.0000e-03}}
  3c/li-euler/dt=0.0025: {fibre: {elements: 60, k_el: 5.0e5, Re_p: 0.15}, start: upward, integrator: {scheme: li-euler, dt: 2.5000e-03}}
  3c/li-bdf2/dt=0.04: {fibre: {elements: 60, k_el: 5.0e5, Re_p: 0.15}, start: upward, integrator: {scheme: li-bdf2, dt: 4.0000e-02}}
  3c/li-bdf2/dt=0.02: {fibre: {elements: 60, k_el: 5.0e5, Re_p: 0.15}, start: upward, integrator: {scheme: li-bdf2, dt: 2.0000e-02}}
  3c/li-bdf2/dt=0.01: {fibre: {elements: 60, k_el: 5.0e5, Re_p: 0.15}, start: upward, integrator: {scheme: li-bdf2, dt: 1.0000e-02}}
  3c/li-bdf2/dt=0.005: {fibre: {elements: 60, k_el: 5.0e5, Re_p: 0.15}, start: upward, integrator: {scheme: li-bdf2, dt: 5.0000e-03}}
  3c/li-bdf2/dt=0.0025: {fibre: {elements: 60, k_el: 5.0e5, Re_p: 0.15}, start: upward, integrator: {scheme: li-bdf2, dt: 2.5000e-03}}
  3c/adaptive/tol=0.0001: {fibre: {elements: 60, k_el: 5.0e5, Re_p: 0.15}, start: upward, integrator: {scheme: li-euler, dt: null, adaptive: {tol: 1.0e-04}}}
  3c/adaptive/tol=1e-05: {fibre: {elements: 60, k_el: 5.0e5, Re_p: 0.15}, start: upward, integrator: {scheme: li-euler, dt: null, adaptive: {tol: 1.0e-05}}}
  3c/adaptive/tol=1e-06: {fibre: {elements: 60, k_el: 5.0e5, Re_p: 0.15}, start: upward, integrator: {scheme: li-euler, dt: null, adaptive: {tol: 1.0e-06}}}
  3c/adaptive/tol=1e-07: {fibre: {elements: 60, k_el: 5.0e5, Re_p: 0.15}, start: upward, integrator: {scheme: li-euler, dt: null, adaptive: {tol: 1.0e-07}}}
  3c/ref/dt=0.00125: {fibre: {elements: 60, k_el: 5.0e5, Re_p: 0.15}, start: upward, integrator: {scheme: li-bdf2, dt: 1.2500e-03}}
  # Trial 3d
  3d/thesis/dt=5e-05: {fibre: {elements: 60, k_el: 1.0e5, Re_p: 0.15}, start: upward, integrator: {scheme: thesis, dt: 5.0000e-05}}
  3d/thesis/dt=2.5e-05: {fibre: {elements: 60, k_el: 1.0e5, Re_p: 0.15}, start: upward, integrator: {scheme: thesis, dt: 2.5000e-05}}
  3d/thesis/dt=1.25e-05: {fibre: {elements: 60, k_el: 1.0e5, Re_p: 0.15}, start: upward, integrator: {scheme: thesis, dt: 1.2500e-05}}
  3d/li-euler/dt=0.04: {fibre: {elements: 60, k_el: 1.0e5, Re_p: 0.15}, start: upward, integrator: {scheme: li-euler, dt: 4.0000e-02}}
  3d/li-euler/dt=0.02: {fibre: {elements: 60, k_el: 1.0e5, Re_p: 0.15}, start: upward, integrator: {scheme: li-euler, dt: 2.0000e-02}}
  3d/li-euler/dt=0.01: {fibre: {elements: 60, k_el: 1.0e5, Re_p: 0.15}, start: upward, integrator: {scheme: li-euler, dt: 1.0000e-02}}
  3d/li-euler/dt=0.005: {fibre: {elements: 60, k_el: 1.0e5, Re_p: 0.15}, start: upward, integrator: {scheme: li-euler, dt: 5.0000e-03}}
  3d/li-euler/dt=0.0025: {fibre: {elements: 60, k_el: 1.0e5, Re_p: 0.15}, start: upward, integrator: {scheme: li-euler, dt: 2.5000e-03}}
  3d/li-bdf2/dt=0.04: {fibre: {elements: 60, k_el: 1.0e5, Re_p: 0.15}, start: upward, integrator: {scheme: li-bdf2, dt: 4.0000e-02}}
  3d/li-bdf2/dt=0.02: {fibre: {elements: 60, k_el: 1.0e5, Re_p: 0.15}, start: upward, integrator: {scheme: li-bdf2, dt: 2.0000e-02}}
  3d/li-bdf2/dt=0.01: {fibre: {elements: 60, k_el: 1.0e5, Re_p: 0.15}, start: upward, integrator: {scheme: li-bdf2, dt: 1.0000e-02}}
  3d/li-bdf2/dt=0.005: {fibre: {elements: 60, k_el: 1.0e5, Re_p: 0.15}, start: upward, integrator: {scheme: li-bdf2, dt: 5.0000e-03}}
  3d/li-bdf2/dt=0.0025: {fibre: {elements: 60, k_el: 1.0e5, Re_p: 0.15}, start: upward, integrator: {scheme: li-bdf2, dt: 2.5000e-03}}
  3d/adaptive/tol=0.0001: {fibre: {elements: 60, k_el: 1.0e5, Re_p: 0.15}, start: upward, integrator: {scheme: li-euler, dt: null, adaptive: {tol: 1.0e-04}}}
  3d/adaptive/tol=1e-05: {fibre: {elements: 60, k_el: 1.0e5, Re_p: 0.15}, start: upward, integrator: {scheme: li-euler, dt: null, adaptive: {tol: 1.0e-05}}}
  3d/adaptive/tol=1e-06: {fibre: {elements: 60, k_el: 1.0e5, Re_p: 0.15}, start: upward, integrator: {scheme: li-euler, dt: null, adaptive: {tol: 1.0e-06}}}
  3d/adaptive/tol=1e-07: {fibre: {elements: 60, k_el: 1.0e5, Re_p: 0.15}, start: upward, integrator: {scheme: li-euler, dt: null, adaptive: {tol: 1.0e-07}}}
  3d/ref/dt=0.00125: {fibre: {elements: 60, k_el: 1.0e5, Re_p: 0.15}, start: upward, integrator: {scheme: li-bdf2, dt: 1.2500e-03}}
  # Trial 3e
  3e/thesis/dt=0.0002: {fibre: {elements: 60, k_el: 1.0e4, Re_p: 0.15}, start: upward, integrator: {scheme: thesis, dt: 2.0000e-04}}
  3e/thesis/dt=0.0001: {fibre: {elements: 60, k_el: 1.0e4, Re_p: 0.15}, start: upward, integrator: {scheme: thesis, dt: 1.0000e-04}}
  3e/thesis/dt=5e-05: {fibre: {elements: 60, k_el: 1.0e4, Re_p: 0.15}, start: upward, integrator: {scheme: thesis, dt: 5.0000e-05}}
  3e/thesis/dt=2.5e-05: {fibre: {elements: 60, k_el: 1.0e4, Re_p: 0.15}, start: upward, integrator: {scheme: thesis, dt: 2.5000e-05}}
  3e/li-euler/dt=0.04: {fibre: {elements: 60, k_el: 1.0e4, Re_p: 0.15}, start: upward, integrator: {scheme: li-euler, dt: 4.0000e-02}}
  3e/li-euler/dt=0.02: {fibre: {elements: 60, k_el: 1.0e4, Re_p: 0.15}, start: upward, integrator: {scheme: li-euler, dt: 2.0000e-02}}
  3e/li-euler/dt=0.01: {fibre: {elements: 60, k_el: 1.0e4, Re_p: 0.15}, start: upward, integrator: {scheme: li-euler, dt: 1.0000e-02}}
  3e/li-euler/dt=0.005: {fibre: {elements: 60, k_el: 1.0e4, Re_p: 0.15}, start: upward, integrator: {scheme: li-euler, dt: 5.0000e-03}}
  3e/li-euler/dt=0.0025: {fibre: {elements: 60, k_el: 1.0e4, Re_p: 0.15}, start: upward, integrator: {scheme: li-euler, dt: 2.5000e-03}}
  3e/li-bdf2/dt=0.04: {fibre: {elements: 60, k_el: 1.0e4, Re_p: 0.15}, start: upward, integrator: {scheme: li-bdf2, dt: 4.0000e-02}}
  3e/li-bdf2/dt=0.02: {fibre: {elements: 60, k_el: 1.0e4, Re_p: 0.15}, start: upward, integrator: {scheme: li-bdf2, dt: 2.0000e-02}}
  3e/li-bdf2/dt=0.01: {fibre: {elements: 60, k_el: 1.0e4, Re_p: 0.15}, start: upward, integrator: {scheme: li-bdf2, dt: 1.0000e-02}}
  3e/li-bdf2/dt=0.005: {fibre: {elements: 60, k_el: 1.0e4, Re_p: 0.15}, start: upward, integrator: {scheme: li-bdf2, dt: 5.0000e-03}}
  3e/li-bdf2/dt=0.0025: {fibre: {elements: 60, k_el: 1.0e4, Re_p: 0.15}, start: upward, integrator: {scheme: li-bdf2, dt: 2.5000e-03}}
  3e/adaptive/tol=0.0001: {fibre: {elements: 60, k_el: 1.0e4, Re_p: 0.15}, start: upward, integrator: {scheme: li-euler, dt: null, adaptive: {tol: 1.0e-04}}}
  3e/adaptive/tol=1e-05: {fibre: {elements: 60, k_el: 1.0e4, Re_p: 0.15}, start: upward, integrator: {scheme: li-euler, dt: null, adaptive: {tol: 1.0e-05}}}
  3e/adaptive/tol=1e-06: {fibre: {elements: 60, k_el: 1.0e4, Re_p: 0.15}, start: upward, integrator: {scheme: li-euler, dt: null, adaptive: {tol: 1.0e-06}}}
  3e/adaptive/tol=1e-07: {fibre: {elements: 60, k_el: 1.0e4, Re_p: 0.15}, start: upward, integrator: {scheme: li-euler, dt: null, adaptive: {tol: 1.0e-07}}}
  3e/ref/dt=0.00125: {fibre: {elements: 60, k_el: 1.0e4, Re_p: 0.15}, start: upward, integrator: {scheme: li-bdf2, dt: 1.2500e-03}}
