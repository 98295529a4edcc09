# Trial 3(e) (Sec. 3.3.1, Fig. 3.21b): the most flexible 60-element fibre, k_el = 1e4,
# given here by its dimensionless groups. The thesis estimated TG = 148 by eye.
fibre: {elements: 60, k_el: 1.0e4, Re_p: 0.15, wall_ratio: 0.0, inertia: cylinder}
start: upward
effects: [drag, inertia, stretching, bending, no_slip]
integrator: {scheme: thesis, dt: 2.0e-4}
stop: {angle_deg: 360}
record: {every: 0.5}
