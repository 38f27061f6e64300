"""SlowFeatureSystem: the IncSFA-ROC abstraction estimator of seed 002 Sec.
5.2 as a Drake system.

Ports
  input  ``observation``       x(t), the observation (both eye images,
                               flattened and concatenated)
  input  ``abstracted_state``  the index of the robot's abstracted state
                               s^Phi (the roadmap node), whose ROC node the
                               slow-feature output activates
  input  ``gate``              1 to train, 0 to hold the module (the gating
                               of Sec. 5.2: a frozen module, or an
                               observation another module already encodes)
  output ``slow_features``     y(t) = phi(x(t)) (n_components)
  output ``estimation_error``  xi(t), the sum of the ROC nodes' errors
  output ``abstraction``       y(t) discretised to -1 / +1 per component,
                               the two abstracted states per feature of
                               Sec. 6 ("Target-option's reinforcement
                               learner")

Every ``period`` seconds a periodic unrestricted update reads the inputs;
with the gate open it trains IncSFA on x(t) (:meth:`~drake_curio.learning.sfa.IncSFA.partial_fit`,
the derivative taken from the previous update's sample) and then activates
the ROC node of the abstracted state with y(t) (:meth:`~drake_curio.learning.roc.RocEstimator.update`);
closed, it only estimates: xi_j of the node for y(t), nothing learnt.  The
module (IncSFA + ROC) lives in abstract state, which Drake copies before
every unrestricted update: its cost is that of copying IncSFA's K x I
matrix (benchmarks/slow_feature.py prints it).
"""

from __future__ import annotations

import numpy as np
from pydrake.common.value import Value
from pydrake.systems.framework import LeafSystem

from drake_curio.learning.abstraction import AbstractionModule
from drake_curio.learning.roc import RocEstimator
from drake_curio.learning.sfa import IncSFA


class SlowFeatureSystem(LeafSystem):
    def __init__(self, observation_size: int, n_states: int, period: float, sfa: IncSFA | None = None,
                 roc: RocEstimator | None = None):
        super().__init__()
        if not period > 0:
            raise ValueError(f"SlowFeatureSystem: period={period}; must be > 0")
        sfa = sfa if sfa is not None else IncSFA(dtype="float32", random_state=0)
        roc = roc if roc is not None else RocEstimator(n_states, sfa.n_components)
        if len(roc.nodes) != n_states or roc.nodes[0].dim != sfa.n_components:
            raise ValueError(f"SlowFeatureSystem: the ROC estimator has {len(roc.nodes)} nodes of dimension "
                             f"{roc.nodes[0].dim}; need {n_states} of dimension {sfa.n_components}")
        self.period, self.n_states = period, n_states
        self._observation = self.DeclareVectorInputPort("observation", observation_size)
        self._state = self.DeclareVectorInputPort("abstracted_state", 1)
        self._gate = self.DeclareVectorInputPort("gate", 1)
        self._module = self.DeclareAbstractState(Value[object](AbstractionModule(sfa, roc)))
        n = sfa.n_components
        module_only = {self.abstract_state_ticket(self._module)}
        self.DeclareVectorOutputPort("slow_features", n, self._calc_features, prerequisites_of_calc=module_only)
        self.DeclareVectorOutputPort("estimation_error", 1, self._calc_error, prerequisites_of_calc=module_only)
        self.DeclareVectorOutputPort("abstraction", n, self._calc_abstraction, prerequisites_of_calc=module_only)
        self.DeclarePeriodicUnrestrictedUpdateEvent(period, 0.0, self._update)

    def module(self, context) -> AbstractionModule:
        return context.get_abstract_state(self._module).get_value()

    def _update(self, context, state) -> None:
        module: AbstractionModule = state.get_mutable_abstract_state(self._module).get_mutable_value()
        x = np.asarray(self._observation.Eval(context), dtype=float)
        s = float(self._state.Eval(context)[0])
        if not (s == int(s) and 0 <= s < self.n_states):
            raise ValueError(f"SlowFeatureSystem: abstracted_state={s}; must be an integer in 0..{self.n_states - 1}")
        module.step(x, int(s), bool(self._gate.Eval(context)[0] > 0.5))

    def _calc_features(self, context, output) -> None:
        output.SetFromVector(self.module(context).output)

    def _calc_error(self, context, output) -> None:
        output.SetFromVector([self.module(context).error])

    def _calc_abstraction(self, context, output) -> None:
        output.SetFromVector(np.where(self.module(context).output >= 0.0, 1.0, -1.0))
