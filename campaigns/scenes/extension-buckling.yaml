# A flexible fibre along the compressional axis of planar extension, U = G (x, -y), buckles:
# its elasto-viscous number eta = zeta L^4 / (EI) = 192 N^4 / k_el is 150, above the chain's
# threshold of 124.9 at N = 20 (123.5 for the continuum; fibrerun.physics.buckling). Overdamped,
# inextensible; a slight arc starts the symmetric mode, which grows about 2 times per unit of t*.
fibre: {elements: 20, k_el: 2.048e5, Re_p: 0.01}
flow: planar_extension
start: {shape: arc, curvature: 1.0e-4, anchor: centred}
effects: [drag, inextensible, bending, no_slip]
integrator: {scheme: li-bdf2, dt: 0.005}
stop: {t_end: 8.0}
record: {every: 0.1}
