# Sprung mass and driver. Vehicle coordinates (ISO 8855): x forward, y left,
# z up, metres; origin on the ground under the front axle centre line at design
# ride height. Inertias about each mass's own CG, in vehicle axes.
#
# Targets for the whole car (engineering estimates for the 2020-2025 top class;
# the shared reference public-fs-car-data.md gives 190-230 kg for the older
# cars of the open-source simulators): 185 kg without driver (top 4WD cars
# report roughly 165-200 kg: a carbon monocoque, carbon rims and a ~6.5 kWh
# accumulator), 260 kg with a 75 kg driver, 48 % of the weight on the front
# axle (four equal motors and a central accumulator put it near the middle),
# total CG 0.25 m high (the low end of the reference's 0.245-0.27 m: pullrod
# rear, low accumulator).
sprung:
  # 185 kg car - 4 x (2.5 upright + 4.6 hub motor + 4.5 wheel) - 4 x 0.25 rockers - 0.8 rack.
  mass: 136.8
  # x, z solved so that the whole car (unsprung masses at the axles, driver
  # below) has its CG at x = -0.819 m (48 % front on the 1.575 m wheelbase)
  # and z = 0.25 m (README.md shows the arithmetic; fst-drake check prints it).
  cg: [-0.900, 0.0, 0.221]
  # Engineering estimate: the FST 05e's [15, 65, 72] kg m^2 for its 186 kg
  # body scaled by mass (137 / 186 = 0.74); the hub motors at the corners add
  # their own ~46 kg at ~1 m to the car's yaw inertia in the plant.
  inertia: [11.0, 48.0, 53.0]
driver:
  # 75 kg, seated as in the FST 05e (engineering estimate).
  mass: 75.0
  cg: [-0.70, 0.0, 0.30]
  inertia: [3.5, 4.5, 2.0]
