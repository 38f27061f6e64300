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
