# Trial 1(a) (Sec. 3.2.1, Table 3.6): as 1(b) with the angular correction (Eq. 2.26).
# Only the listing's printed tridiagonal routine reproduces it (t360 47.47 against the
# thesis's 47.4; an exact Thomas solve gives 46.89).
fibre: {elements: 10, outer_radius: 1.0e-4, wall_ratio: 0.0, wall_density: 1000.0,
        youngs_modulus: 100.0, inertia: sphere}
fluid: {viscosity: 1.0e-3, density: 1000.0, shear_rate: 10.0}
start: centred
effects: [drag, inertia, stretching, bending, no_slip, angular_correction]
integrator: {scheme: thesis, dt: 1.0e-5, tridiagonal: listing}
stop: {angle_deg: 360}
record: {every: 0.1}
