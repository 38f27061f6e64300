# The playroom of seed 004 Sec. 4.2: a walled 2 m x 2 m room, the mobile robot
# on the floor's x, y and the toy.  Both scenes (playroom-static, playroom-toy)
# use it; what the robot senses and does differs (drake_curio.experiments.playroom).
directives:
- add_model:
    name: room
    file: package://drake_curio/playroom/room.sdf
- add_weld:
    parent: world
    child: room::floor
- add_model:
    name: mobile
    file: package://drake_curio/playroom/mobile_robot.sdf
- add_model:
    name: toy
    file: package://drake_curio/playroom/toy.sdf
