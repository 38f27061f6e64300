# Written by drake_curio.experiments.icub_toys.toy_models from icub_toys.dmd.yaml: the textured toys.
# The iCub (icub-models, converted by drake_curio.scenes.icub_assets) with its root
# welded above the floor, facing +x, at a table (seeds 000 and 002).
directives:
- add_model:
    name: icub
    file: package://iCub/robots/iCubGazeboV2_7/model.urdf
- add_weld:
    parent: world
    child: icub::root_link
    X_PC:
      translation: [0.0, 0.0, 0.62]
      rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
- add_model:
    name: table
    file: package://drake_curio/props/table.sdf
- add_weld:
    parent: world
    child: table::surface
    X_PC:
      translation: [0.62, 0.0, 0.50]
# Seed 000, Sec. V-A: the five toys.  The caregiver shows one at a time; the
# others wait at the far end of the table, out of the overhead camera's view.
- add_model:
    name: dog
    file: package://drake_curio/toys/textured/dog.sdf
    default_free_body_pose:
      dog:
        base_frame: world
        translation: [0.32, 0.0, 0.5005]
- add_model:
    name: ball
    file: package://drake_curio/toys/textured/ball.sdf
    default_free_body_pose:
      ball:
        base_frame: world
        translation: [0.95, -0.2, 0.5005]
- add_model:
    name: bear
    file: package://drake_curio/toys/textured/bear.sdf
    default_free_body_pose:
      bear:
        base_frame: world
        translation: [0.95, 0.0, 0.5005]
- add_model:
    name: car
    file: package://drake_curio/toys/textured/car.sdf
    default_free_body_pose:
      car:
        base_frame: world
        translation: [0.95, 0.20000000000000007, 0.5005]
- add_model:
    name: cubes
    file: package://drake_curio/toys/textured/cubes.sdf
    default_free_body_pose:
      cubes:
        base_frame: world
        translation: [0.95, 0.4, 0.5005]
