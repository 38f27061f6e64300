"""What the camera sees of a view, as a real RGB-D camera would (seed 000
Sec. V: the iCub looks at the toys through a Kinect-like sensor, "4 x 480
x 640" RGB-D images, in a lab whose light is not controlled).

Per view, drawn from the view's own generator:

``lighting``     one of the first ``lightings`` light setups of
                 :data:`LIGHTS` (render engines with other lights; 0 is
                 Drake's camera headlight, the only one before), chosen in
                 the camera's context (``RgbdSensor.SetColorRenderCamera``);
``gain``         a brightness and colour gain per channel, exp(N(0, gain)):
                 the light's intensity and colour temperature;
``view_shift``   the camera moved by N(0, view_shift) m along each axis and
``view_turn``    turned by N(0, view_turn) degrees about a random axis
                 (``RgbdSensor.SetX_PB``), for colour and depth alike;
``blur``         the optics' blur: a Gaussian of that standard deviation
                 (pixels) over the colour image (a Kinect's RGB camera is
                 soft at 640 x 480), drawing nothing from the generator;
``rgb_noise``    additive Gaussian noise of that standard deviation (8-bit
                 levels) on every channel;
``depth_noise``  additive Gaussian noise of ``depth_noise`` z^2 m on a
                 depth z (m): a structured-light sensor's error grows with
                 the square of the distance (1.5 mm at 0.85 m for 0.002).

With every amount 0 and one lighting the images are the renderer's, as
before.  The camera's parameters are put back after each view.
"""

from __future__ import annotations

import numpy as np

LIGHTS = (
    (),  # Drake's default: one white headlight in the camera frame
    (("camera", (0.0, 0.0, 1.0), 0.35, (1.0, 1.0, 1.0)), ("world", (0.5, 0.4, -1.0), 0.9, (1.0, 1.0, 1.0))),
    (("camera", (0.0, 0.0, 1.0), 0.45, (1.0, 0.93, 0.82)), ("world", (-0.6, -0.3, -1.0), 0.8, (1.0, 0.9, 0.75))),
)
"""Light setups: per setup, its directional lights as (frame, direction,
intensity, colour); the first is Drake's default headlight."""


def renderer_name(lighting: int) -> str:
    return f"icub_toys_lights_{lighting}"


def renderers(lightings: int) -> dict:
    """The render engines of the light setups 1 .. lightings - 1 (setup 0 is
    the camera's own renderer): name -> RenderEngineVtkParams."""
    from pydrake.geometry import LightParameter, RenderEngineVtkParams, Rgba

    engines = {}
    for k in range(1, lightings):
        lights = [LightParameter(type="directional", frame=frame, direction=list(direction), intensity=intensity,
                                 color=Rgba(*colour, 1.0)) for frame, direction, intensity, colour in LIGHTS[k]]
        engines[renderer_name(k)] = RenderEngineVtkParams(lights=lights)
    return engines


def _turn(rng: np.random.Generator, degrees: float):
    from pydrake.common.eigen_geometry import AngleAxis
    from pydrake.math import RotationMatrix

    axis = rng.normal(size=3)
    angle = np.deg2rad(degrees) * rng.normal()
    return RotationMatrix(AngleAxis(angle, axis / np.linalg.norm(axis)))


def look(sensor, context, colour_port, depth_port, config, rng: np.random.Generator):
    """(RGB uint8 (h, w, 3), depth float32 m (h, w)) of the view in
    ``context`` (the root context holding ``sensor``'s), through ``sensor``
    as ``config`` (an IcubToysConfig) makes it look (module docstring)."""
    from pydrake.geometry import ColorRenderCamera, RenderCameraCore
    from pydrake.math import RigidTransform

    own = sensor.GetMyMutableContextFromRoot(context)
    # copies: the getters return references into the context, which SetX_PB would move with the camera
    X_PB, camera = RigidTransform(sensor.GetX_PB(own)), ColorRenderCamera(sensor.GetColorRenderCamera(own))
    lighting = int(rng.integers(config.lightings))
    gain = np.exp(config.gain * rng.normal(size=3))
    moved = config.view_shift > 0 or config.view_turn > 0
    if moved:
        shift = RigidTransform(_turn(rng, config.view_turn), config.view_shift * rng.normal(size=3))
        sensor.SetX_PB(own, X_PB @ shift)
    if lighting:
        core = camera.core()
        sensor.SetColorRenderCamera(own, ColorRenderCamera(
            RenderCameraCore(renderer_name(lighting), core.intrinsics(), core.clipping(), core.sensor_pose_in_camera_body()),
            camera.show_window()))
    try:
        colour = np.array(colour_port.Eval(context).data[:, :, :3], dtype=float)
        depth = np.array(depth_port.Eval(context).data[:, :, 0], dtype=np.float32)
    finally:
        if moved:
            sensor.SetX_PB(own, X_PB)
        if lighting:
            sensor.SetColorRenderCamera(own, camera)
    colour = colour * gain
    if config.blur > 0:
        import cv2

        colour = cv2.GaussianBlur(colour, (0, 0), config.blur)
    if config.rgb_noise > 0:
        colour += config.rgb_noise * rng.normal(size=colour.shape)
    if config.depth_noise > 0:
        seen = np.isfinite(depth)
        depth[seen] += (config.depth_noise * depth[seen] ** 2 * rng.normal(size=int(seen.sum()))).astype(np.float32)
    return np.clip(np.rint(colour), 0, 255).astype(np.uint8), depth
