"""``Maybe``: an abstract state or port value that may hold nothing.  Drake's
bindings from 1.58 on refuse None itself as an abstract value
(``Value[object](None)`` raises), so a system whose state may be empty (no
motion yet, no trial yet) holds a ``Maybe`` and reads its ``value``."""

from __future__ import annotations

import dataclasses as dc


@dc.dataclass(frozen=True)
class Maybe:
    value: object = None
