# Trial 3(a) (Sec. 3.3.1, Tables 3.9, 3.10): the rigid 60-element fibre, k_el = 2e6,
# Re_p = 0.15, solid cylinders, no angular correction. Thesis TG = 266.6.
# About 1.3e8 steps: dt is at the explicit scheme's stability limit (about 6/k_el).
fibre: {elements: 60, outer_radius: 1.0e-5, wall_ratio: 0.0, wall_density: 1500.0,
        youngs_modulus: 2.0e6, inertia: cylinder}
fluid: {viscosity: 1.0e-3, density: 1000.0, shear_rate: 1000.0}
start: upward
effects: [drag, inertia, stretching, bending, no_slip]
integrator: {scheme: thesis, dt: 2.0e-6}
stop: {angle_deg: 360}
record: {every: 0.5}
