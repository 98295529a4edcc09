# fibre_O3 key=value ... ; crossing times as printed (4 decimals)
trial_1b:
  args: "n=10 init=centred inertia=sphere corr=0 thomas=full amprho=wall pi=exact phistop=360 phievery=1 tmax=60"
  t: {90: 11.2477, 180: 22.7865, 270: 34.0112, 360: 45.5505}
trial_1a_listing:
  args: "n=10 init=centred inertia=sphere corr=1 thomas=listing amprho=wall pi=exact phistop=360 phievery=1 tmax=60"
  t: {90: 12.4191, 180: 23.8148, 270: 36.0749, 360: 47.4690}
trial_1c:
  args: "n=10 init=upward inertia=cylinder corr=0 thomas=full amprho=wall pi=exact tmax=50 phievery=1"
  t: {90: 11.2138, 180: 22.7947, 270: 33.9739, 360: 45.5559}
  lag_fibre_lengths: 0.016664
trial_2c_listing_defaults:
  args: "n=10 ao=1e-4 G=10 rhofw=1000 kel=1e4 delta=1e-5 corr=1 thomas=listing amprho=fluid pi=listing phistop=360 phievery=1 tmax=100"
  t: {90: 14.5673, 180: 25.8951, 270: 39.5026, 360: 50.8241}
kinked_flexible_n12:
  args: "n=12 ao=1e-4 G=10 rhofw=1000 kel=500 delta=1e-4 corr=0 thomas=full amprho=wall pi=exact kink=4 kinkfac=0.2 phistop=360 phievery=1 tmax=100"
  t: {90: 11.4486, 180: 23.0173, 270: 35.3382, 360: 47.0534}
trial_3a_to_90:
  args: "n=60 ao=1e-5 G=1000 rhofw=1500 kel=2e6 delta=2e-6 corr=0 thomas=full amprho=wall pi=exact phistop=90 phievery=1 tmax=300"
  t: {90: 65.5737}
trial_3e:
  args: "n=60 ao=1e-5 G=1000 rhofw=1500 kel=1e4 delta=2e-4 corr=0 thomas=full amprho=wall pi=exact phistop=360 phievery=1 tmax=300"
  t: {90: 40.0853, 180: 70.0573, 270: 114.5351, 360: 144.4370}
trial_3d_listing:
  args: "n=60 ao=1e-5 G=1000 rhofw=1500 kel=1e5 delta=5e-5 corr=0 thomas=listing amprho=wall pi=exact phistop=360 phievery=1 tmax=300 init=upward inertia=cylinder"
  t: {90: 54.1355, 180: 108.3430, 270: 161.7692, 360: 211.4618}
trial_3e_listing:
  args: "n=60 ao=1e-5 G=1000 rhofw=1500 kel=1e4 delta=2e-4 corr=0 thomas=listing amprho=wall pi=exact phistop=360 phievery=1 tmax=300 init=upward inertia=cylinder"
  t: {90: 40.1005, 180: 70.1363, 270: 114.2943, 360: 144.0319}
