# Classic quasi-static suspension design cases for the FST 05e (fst-drake loadcase --cases ...).
#
# Each case is a steady acceleration of the whole car in g (ISO 8855: ax + forward, so braking is
# negative; ay + left, so a left-hand corner is positive) with az the vertical load factor
# (1 = the car's weight, 3 = a 3 g bump on all four wheels), and the speed for the aero. The levels
# are the usual FS design values (engineering practice, not a rule): a 3 g bump, about the car's
# grip in cornering, braking and traction (the .tir file's peak mu is ~1.5-1.7 at these loads), and
# their combinations at reduced levels. tire_limit (default true) caps each tire at its friction
# ellipse, so a case beyond the tires' grip is reported as limited instead of giving loads the car
# cannot see on flat ground; the bump combinations set it false on purpose (a kerb strike in a
# corner is not friction-limited at the levels a designer must cover).
cases:
  static:
    description: "the car at rest, driver in"
    az_g: 1.0
  # The classic 3 g bump. Against a dynamic bump strike (scenarios/bump.yaml: the ride event at
  # 40 km/h over a 30 mm x 0.5 m (1 - cos) bump across the road; fst-drake loads RUN_FOLDER), measured
  # on the representative car, pydrake 1.51.1, 2 ms step: the strike's peak front tire load is 2546 N,
  # 3.6 x the 706 N static corner load; its pushrod compressions are 2331 N front and 2478 N rear,
  # against this case's 2366 N and 2801 N (1.5 % and 13 % above the strike); the lower wishbone legs
  # 1242 N (strike, front rear leg) against 1283 N. The strike also puts 160 N of tension into the
  # pushrods as the wheels rebound, which no quasi-static case has. So the 3 g case covers a strike of
  # that size with little margin at the front: a harder strike (a kerb, a pothole) needs its own run.
  bump:
    description: "3 g vertical on all four wheels"
    az_g: 3.0
  cornering_left:
    description: "steady left-hand corner at the tires' limit, 15 m/s"
    ay_g: 1.5
    speed_mps: 15.0
  cornering_right:
    description: "steady right-hand corner at the tires' limit, 15 m/s"
    ay_g: -1.5
    speed_mps: 15.0
  braking:
    description: "hard braking from speed, 25 m/s"
    ax_g: -1.6
    speed_mps: 25.0
  traction:
    description: "full traction out of a slow corner, 10 m/s"
    ax_g: 0.8
    speed_mps: 10.0
  braking_cornering:
    description: "trail braking into a left-hand corner, 15 m/s"
    ax_g: -1.1
    ay_g: 1.1
    speed_mps: 15.0
  traction_cornering:
    description: "power out of a left-hand corner, 12 m/s"
    ax_g: 0.5
    ay_g: 1.2
    speed_mps: 12.0
  bump_cornering:
    description: "2 g bump in a 1.2 g left-hand corner"
    ay_g: 1.2
    az_g: 2.0
    speed_mps: 15.0
    tire_limit: false
  bump_braking:
    description: "2 g bump under 1.2 g braking"
    ax_g: -1.2
    az_g: 2.0
    speed_mps: 20.0
    tire_limit: false
