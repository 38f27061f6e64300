"""ObjectRecognizer: seed 000's incremental recogniser
(:class:`~drake_curio.learning.recognition.Recognizer`) as a Drake system.

Ports
  input  ``color_image``  ImageRgba8U (an RgbdSensor's)
  input  ``depth_image``  ImageDepth32F (metres)
  input  ``label``        [index into ``labels``] of the object the teacher
                          names, -1 for none (the view is then recognised,
                          not learnt)
  output ``recognition``  [p_m1, p_m2, b_m1, b_m2, n_m1, n_m2, gamma, seen]:
                          the last view's recognition (objects as indices
                          into ``labels``, -1 for none), its competence for
                          the label (c1 when no label) and 1 when an object
                          was in view

A view is taken at a forced unrestricted update (``ExecuteForcedEvents``,
what a controller calls once the scene has settled) and, with ``period``,
also periodically.  The recogniser lives in abstract state; the output
reads the state only.
"""

from __future__ import annotations

import numpy as np
from pydrake.common.value import Value
from pydrake.systems.framework import LeafSystem
from pydrake.systems.sensors import ImageDepth32F, ImageRgba8U

from drake_curio.learning.recognition import Recognizer, RecognizerConfig

RECOGNITION = ("p_m1", "p_m2", "b_m1", "b_m2", "n_m1", "n_m2", "gamma", "seen")


def _nothing_seen(recognizer: Recognizer) -> np.ndarray:
    return np.r_[0.0, 0.0, -1.0, -1.0, 0.0, 0.0, recognizer.config.c1, 0.0]


class _Held:
    def __init__(self, recognizer: Recognizer):
        self.recognizer, self.last = recognizer, _nothing_seen(recognizer)


class ObjectRecognizer(LeafSystem):
    def __init__(self, labels, config: RecognizerConfig = RecognizerConfig(), period: float | None = None):
        super().__init__()
        self.labels = tuple(labels)
        self._colour = self.DeclareAbstractInputPort("color_image", Value(ImageRgba8U()))
        self._depth = self.DeclareAbstractInputPort("depth_image", Value(ImageDepth32F()))
        self._label = self.DeclareVectorInputPort("label", 1)
        self._held = self.DeclareAbstractState(Value[object](_Held(Recognizer(config))))
        self.DeclareVectorOutputPort("recognition", len(RECOGNITION), self._calc,
                                     prerequisites_of_calc={self.all_state_ticket()})
        self.DeclareForcedUnrestrictedUpdateEvent(self._look)
        if period is not None:
            if not period > 0:
                raise ValueError(f"ObjectRecognizer: period={period}; must be > 0")
            self.DeclarePeriodicUnrestrictedUpdateEvent(period, 0.0, self._look)

    def recognizer(self, context) -> Recognizer:
        return context.get_abstract_state(self._held).get_value().recognizer

    def _look(self, context, state) -> None:
        held: _Held = state.get_mutable_abstract_state(self._held).get_mutable_value()
        colour = np.asarray(self._colour.Eval(context).data)[:, :, :3]
        depth = np.asarray(self._depth.Eval(context).data)[:, :, 0]
        index = int(round(self._label.Eval(context)[0]))
        if not -1 <= index < len(self.labels):
            raise ValueError(f"ObjectRecognizer: label {index}; must be -1 or an index below {len(self.labels)}")
        seen = held.recognizer.observe(colour, depth, self.labels[index] if index >= 0 else None)
        if seen is None:
            held.last = _nothing_seen(held.recognizer)
            return
        result, gamma = seen
        code = {None: -1.0, **{name: float(i) for i, name in enumerate(self.labels)}}
        held.last = np.r_[result.p_m1, result.p_m2, code[result.b_m1], code[result.b_m2], result.n_m1, result.n_m2,
                          gamma, 1.0]

    def _calc(self, context, output) -> None:
        output.SetFromVector(context.get_abstract_state(self._held).get_value().last)
