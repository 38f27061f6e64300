# The planar arm (explauto's standard example) with its base at the origin of
# a horizontal plane 0.5 m above the floor; x forward, y to the left.
directives:
- add_model:
    name: arm
    file: package://drake_curio/planar_arm/planar_arm.urdf
- add_weld:
    parent: world
    child: arm::base
    X_PC:
      translation: [0.0, 0.0, 0.5]
