# Seed 003's fishing arm (models/fishing_rod, written by
# drake_curio.experiments.fishing_rod.model): its base on a post 0.5 m above
# the water, the plane z = 0; x forward over the water, y to the left.
directives:
- add_model:
    name: fishing_rod
    file: package://drake_curio/fishing_rod/fishing_rod.urdf
- add_weld:
    parent: world
    child: fishing_rod::base
    X_PC:
      translation: [0.0, 0.0, 0.5]
# The water, drawn (no collision geometry): Y = [-1, 1]^2, centred where y = (0, 0) lands.
- add_model:
    name: water
    file: package://drake_curio/props/water.sdf
- add_weld:
    parent: world
    child: water::surface
    X_PC:
      translation: [0.59, 0.0, 0.0]
