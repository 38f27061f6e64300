# Seed 001, Sec. III-A: the Poppy torso sits on a table in front of a 10" tablet.
# World frame: origin on the floor, z up; the robot faces +x.
directives:
- add_model:
    name: table
    file: package://drake_curio/props/table.sdf
- add_weld:
    parent: world
    child: table::surface
    X_PC:
      translation: [0.25, 0.0, 0.72]
- add_model:
    name: poppy
    file: package://drake_curio/poppy_torso/poppy_torso.urdf
- add_weld:
    parent: world
    child: poppy::base
    X_PC:
      translation: [0.0, 0.0, 0.72]
      rotation: !Rpy { deg: [0.0, 0.0, 90.0] }
- add_model:
    name: tablet
    file: package://drake_curio/props/tablet.sdf
- add_weld:
    parent: world
    child: tablet::__model__
    X_PC:
      translation: [0.20, -0.06, 0.72]
      rotation: !Rpy { deg: [0.0, 0.0, 90.0] }
