# Trial 1(b) (thesis Sec. 3.2.1, Table 3.7): the Yamamoto-Matsuoka rigid 10-sphere chain,
# centred on the origin, no angular correction. Re_p = 0.1, k_el = 1e4.
# Thesis: t90/t180/t270/t360 = 11.2 / 22.8 / 34.1 / 45.6.
fibre: {elements: 10, outer_radius: 1.0e-4, wall_ratio: 0.0, wall_density: 1000.0,
        youngs_modulus: 100.0, inertia: sphere}
fluid: {viscosity: 1.0e-3, density: 1000.0, shear_rate: 10.0}
start: centred
effects: [drag, inertia, stretching, bending, no_slip]
integrator: {scheme: thesis, dt: 1.0e-5, tridiagonal: exact}
stop: {angle_deg: 360}
record: {every: 0.1}
