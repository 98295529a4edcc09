# Trial 1(c) (Sec. 3.2.1, Fig. 3.17): solid-cylinder elements extending upward from the
# origin; the fibre rotates and translates. The centroid advances one fibre length per
# dt* = 2 and lags 0.0165 fibre lengths behind the fluid at Re_p = 0.1.
fibre: {elements: 10, outer_radius: 1.0e-4, wall_ratio: 0.0, wall_density: 1000.0,
        youngs_modulus: 100.0, inertia: cylinder}
fluid: {viscosity: 1.0e-3, density: 1000.0, shear_rate: 10.0}
start: upward
effects: [drag, inertia, stretching, bending, no_slip]
integrator: {scheme: thesis, dt: 1.0e-5}
stop: {t_end: 50.0}
record: {every: 0.1}
